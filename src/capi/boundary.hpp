// The C API's boundary: every dancenet_* function runs its body inside boundary(), which turns
// any exception into a dancenet_status and the thread's one-line message, so none crosses
// into C. Private to src/capi.
#pragma once

#include "dancenet/dancenet.h"

#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dancenet::capi {

// A failure with the status it reports: thrown by require() (DANCENET_ERROR_ARGUMENT) and by
// with_status() for what a step of the library threw.
struct Failure : std::runtime_error {
  Failure(dancenet_status s, const std::string& what) : std::runtime_error(what), status(s) {}
  dancenet_status status;
};

// Records `message` as this thread's last error: copied into a fixed thread-local buffer
// (never allocates, so never throws), newlines turned into spaces.
void set_last_error(const char* message) noexcept;

// Throws an argument failure "NAME must not be NULL" when `p` is null.
inline void require(const void* p, const char* name) {
  if (!p) throw Failure(DANCENET_ERROR_ARGUMENT, std::string(name) + " must not be NULL");
}

// Runs `step`, reporting what it throws (other than memory exhaustion) with `status`.
template <class Step>
auto with_status(dancenet_status status, Step&& step) -> decltype(step()) {
  try {
    return std::forward<Step>(step)();
  } catch (const Failure&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw Failure(status, e.what());
  }
}

// Runs `body`: DANCENET_OK, or the status and message of what it threw (a plain exception
// from the library is DANCENET_ERROR_FAILED).
template <class Body>
dancenet_status boundary(Body&& body) noexcept {
  try {
    std::forward<Body>(body)();
    return DANCENET_OK;
  } catch (const Failure& e) {
    set_last_error(e.what());
    return e.status;
  } catch (const std::bad_alloc&) {
    set_last_error("out of memory");
    return DANCENET_ERROR_MEMORY;
  } catch (const std::exception& e) {
    set_last_error(e.what());
    return DANCENET_ERROR_FAILED;
  } catch (...) {
    set_last_error("unknown error");
    return DANCENET_ERROR_FAILED;
  }
}

// A view into a handle (`name` in messages) of the array `of` picks from it, after the
// common checks: the caller reads it until the handle is freed.
template <class Handle, class T, class Of>
dancenet_status view(const Handle* handle, const char* name, const T** data, size_t* count, Of of) {
  return boundary([&] {
    require(handle, name);
    require(data, "data");
    require(count, "count");
    const std::vector<T>& v = of(*handle);
    *data = v.data();
    *count = v.size();
  });
}

}  // namespace dancenet::capi
