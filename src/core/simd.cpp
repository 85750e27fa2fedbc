// Target selection for Highway's dynamic dispatch.
#include "tessera/simd.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {

std::int64_t CompiledTarget() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace tessera {

HWY_EXPORT(CompiledTarget);

std::string simd_target() { return hwy::TargetName(HWY_DYNAMIC_DISPATCH(CompiledTarget)()); }

namespace {

// The mask of the target in use now (0: no restriction).
std::int64_t& chosen() {
    static std::int64_t target = 0;
    return target;
}

// Every compiled target the machine supports, whatever the restriction in force.
std::vector<std::int64_t> available() {
    hwy::SetSupportedTargetsForTest(0);
    std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
    hwy::SetSupportedTargetsForTest(chosen());
    return targets;
}

}  // namespace

std::vector<std::string> simd_targets() {
    std::vector<std::string> names;
    for (std::int64_t t : available()) names.emplace_back(hwy::TargetName(t));
    return names;
}

bool use_simd_target(std::string_view name) {
    std::int64_t target = 0;
    if (!name.empty()) {
        for (std::int64_t t : available())
            if (name == hwy::TargetName(t)) target = t;
        if (target == 0) return false;
    }
    chosen() = target;
    hwy::SetSupportedTargetsForTest(target);
    return true;
}

}  // namespace tessera
#endif  // HWY_ONCE
