// C++ run-time support without libstdc++.a/libsupc++.a (Debian ships them as V8+ code):
// operator new/delete over newlib's malloc, the libstdc++ "throw" entry points (compiled
// with -fno-exceptions they report and abort) and the pure-virtual handler.
#include <bits/functexcept.h>
#include <cstddef>
#include <cstdlib>
#include <malloc.h>
#include <new>
#include <unistd.h>

extern "C" {
void *__dso_handle = &__dso_handle;
}

namespace {
[[noreturn]] void fatal(const char *what) {
  const char head[] = "leon2: fatal: ";
  write(2, head, sizeof head - 1);
  size_t n = 0;
  while (what[n]) n++;
  write(2, what, n);
  write(2, "\n", 1);
  std::abort();
}
void *allocate(std::size_t n) {
  void *p = std::malloc(n ? n : 1);
  if (!p) fatal("out of memory (operator new)");
  return p;
}
void *allocate_aligned(std::size_t n, std::align_val_t a) {
  void *p = memalign(static_cast<std::size_t>(a), n ? n : 1);
  if (!p) fatal("out of memory (aligned operator new)");
  return p;
}
}  // namespace

void *operator new(std::size_t n) { return allocate(n); }
void *operator new[](std::size_t n) { return allocate(n); }
void *operator new(std::size_t n, const std::nothrow_t &) noexcept { return std::malloc(n ? n : 1); }
void *operator new[](std::size_t n, const std::nothrow_t &) noexcept { return std::malloc(n ? n : 1); }
void *operator new(std::size_t n, std::align_val_t a) { return allocate_aligned(n, a); }
void *operator new[](std::size_t n, std::align_val_t a) { return allocate_aligned(n, a); }
void operator delete(void *p) noexcept { std::free(p); }
void operator delete[](void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t) noexcept { std::free(p); }
void operator delete(void *p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void *p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void *p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept { std::free(p); }

extern "C" void __cxa_pure_virtual() { fatal("pure virtual function called"); }
extern "C" void __cxa_deleted_virtual() { fatal("deleted virtual function called"); }

namespace std {
void __throw_bad_exception() { fatal("bad_exception"); }
void __throw_bad_alloc() { fatal("bad_alloc"); }
void __throw_bad_array_new_length() { fatal("bad_array_new_length"); }
void __throw_bad_cast() { fatal("bad_cast"); }
void __throw_bad_typeid() { fatal("bad_typeid"); }
void __throw_logic_error(const char *s) { fatal(s); }
void __throw_domain_error(const char *s) { fatal(s); }
void __throw_invalid_argument(const char *s) { fatal(s); }
void __throw_length_error(const char *s) { fatal(s); }
void __throw_out_of_range(const char *s) { fatal(s); }
void __throw_out_of_range_fmt(const char *s, ...) { fatal(s); }
void __throw_runtime_error(const char *s) { fatal(s); }
void __throw_range_error(const char *s) { fatal(s); }
void __throw_overflow_error(const char *s) { fatal(s); }
void __throw_underflow_error(const char *s) { fatal(s); }
void __throw_system_error(int) { fatal("system_error"); }
void __throw_future_error(int) { fatal("future_error"); }
void __throw_bad_function_call() { fatal("bad_function_call"); }
}  // namespace std
