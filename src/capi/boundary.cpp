// The thread's last error message, the version, and the release of blocks handed to callers.
#include "boundary.hpp"

#include <cstdlib>

namespace dancenet::capi {
namespace {

thread_local char g_last_error[1024] = "";

}  // namespace

void set_last_error(const char* message) noexcept {
  size_t n = 0;
  for (; message[n] && n + 1 < sizeof g_last_error; ++n)
    g_last_error[n] = (message[n] == '\n' || message[n] == '\r') ? ' ' : message[n];
  g_last_error[n] = '\0';
}

}  // namespace dancenet::capi

extern "C" {

const char* dancenet_version(void) { return DANCENET_VERSION; }

const char* dancenet_last_error(void) { return dancenet::capi::g_last_error; }

void dancenet_free(void* block) { std::free(block); }

}  // extern "C"
