// The frame's memory helpers: what they promise about contents, independent of how they get
// their speed (streamed stores).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include "core/frame_array.h"
#include "core/stream_store.h"

namespace tessera {
namespace {

struct Record {  // a multiple of 16 bytes, as the streamed path wants
    std::uint64_t a, b;
    float c[4];
    std::int32_t d[4];
};
static_assert(sizeof(Record) % 16 == 0);

struct Odd {  // not a multiple of 16: always copied plainly
    std::uint8_t v[13];
};

TEST(FrameMemory, StreamedStoresAreSeenWholeByAnotherThreadAfterTheFence) {
    // One thread streams records into aligned slots (and, 8 bytes off, unaligned ones), fences,
    // and another thread then reads every field back.
    constexpr int kCount = 4096;
    FrameArray<Record> aligned;
    aligned.ensure(kCount);
    std::vector<std::byte> raw((kCount + 1) * sizeof(Record));
    auto* unaligned = reinterpret_cast<Record*>(
        raw.data() + (16 - reinterpret_cast<std::uintptr_t>(raw.data()) % 16) % 16 + 8);
    std::vector<Odd> odd(kCount);
    const auto record = [](int i) {
        Record r{};
        r.a = 0x0123456789abcdefull ^ static_cast<std::uint64_t>(i);
        r.b = static_cast<std::uint64_t>(i) * 977;
        for (int k = 0; k < 4; ++k) {
            r.c[k] = static_cast<float>(i) + 0.25f * static_cast<float>(k);
            r.d[k] = -i * (k + 1);
        }
        return r;
    };
    std::thread writer([&] {
        for (int i = 0; i < kCount; ++i) {
            stream_store(&aligned[i], record(i));
            stream_store(unaligned + i, record(i));
            Odd o;
            for (int k = 0; k < 13; ++k) o.v[k] = static_cast<std::uint8_t>(i + k);
            stream_store(&odd[i], o);
        }
        stream_fence();
    });
    writer.join();
    int wrong = 0;
    for (int i = 0; i < kCount; ++i) {
        const Record want = record(i);
        for (const Record* got : {&aligned[i], unaligned + i}) {
            Record copy;
            std::memcpy(&copy, got, sizeof copy);
            wrong += std::memcmp(&copy, &want, sizeof want) != 0;
        }
        for (int k = 0; k < 13; ++k) wrong += odd[i].v[k] != static_cast<std::uint8_t>(i + k);
    }
    EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace tessera
