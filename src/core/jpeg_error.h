// libjpeg's error handling for tessera's JPEG readers and TREC's codec: libjpeg reports an error
// through error_exit, which must not return, so it jumps back to the caller's setjmp with the
// message. Whatever lies between is skipped: only plain data may live there.
#pragma once

#include <csetjmp>
#include <cstddef>
#include <cstdio>  // jpeglib.h uses FILE and size_t without including their headers

#include <jpeglib.h>

namespace tessera {

inline constexpr std::size_t kJpegMessageSize = 256;

// libjpeg's error manager, extended with where to jump and the message.
struct JpegError {
    jpeg_error_mgr mgr;  // first: libjpeg's pointer to it is a pointer to the whole
    std::jmp_buf jump;
    char message[kJpegMessageSize];
};
static_assert(JMSG_LENGTH_MAX <= kJpegMessageSize);

[[noreturn]] inline void jpeg_error_jump(j_common_ptr ci) {
    auto* e = reinterpret_cast<JpegError*>(ci->err);
    (*ci->err->format_message)(ci, e->message);
    std::longjmp(e->jump, 1);
}

// libjpeg reports corrupt entropy data and premature ends as warnings and carries on with grey:
// a decoder takes every warning for an error. Trace messages (level >= 0) are ignored.
inline void jpeg_warning_jump(j_common_ptr ci, int level) {
    if (level < 0) jpeg_error_jump(ci);
}
inline void jpeg_no_message(j_common_ptr, int) {}
inline void jpeg_no_output(j_common_ptr) {}

// libjpeg's standard manager in `e`, its errors (and, when `warnings_are_errors`, its warnings)
// jumping to e.jump, nothing printed: for ci->err.
inline jpeg_error_mgr* jpeg_errors_to(JpegError& e, bool warnings_are_errors) {
    jpeg_std_error(&e.mgr);
    e.mgr.error_exit = jpeg_error_jump;
    e.mgr.emit_message = warnings_are_errors ? jpeg_warning_jump : jpeg_no_message;
    e.mgr.output_message = jpeg_no_output;
    return &e.mgr;
}

}  // namespace tessera
