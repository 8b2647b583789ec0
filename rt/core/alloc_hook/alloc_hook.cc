// Replaces global operator new/delete and (without sanitizers) malloc/calloc/realloc so that
// every heap allocation is counted by moth::rt::detail::note_allocation(). Linked into
// executables only (tests, moth, benchmarks), never into a library.
//
// With a sanitizer the runtime owns malloc; replacing it would break its bookkeeping, so only
// operator new is counted there and it forwards to the (intercepted) malloc.
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "rt/core/alloc_guard.h"

extern "C" const int moth_alloc_hook_present = 1;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MOTH_HOOK_MALLOC 0
#else
#define MOTH_HOOK_MALLOC 1
#endif

#if MOTH_HOOK_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  moth::rt::detail::note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  moth::rt::detail::note_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) {
  moth::rt::detail::note_allocation();
  return __libc_realloc(ptr, size);
}
void free(void* ptr) { __libc_free(ptr); }
}
#endif

namespace {
void* counted_new(std::size_t size) {
  if (size == 0) size = 1;
#if MOTH_HOOK_MALLOC
  moth::rt::detail::note_allocation();
  void* p = __libc_malloc(size);
#else
  moth::rt::detail::note_allocation();
  void* p = std::malloc(size);
#endif
  return p;
}
void counted_delete(void* p) noexcept {
#if MOTH_HOOK_MALLOC
  __libc_free(p);
#else
  std::free(p);
#endif
}
void* counted_aligned_new(std::size_t size, std::align_val_t align) {
  moth::rt::detail::note_allocation();
  void* p = nullptr;
  const std::size_t a = static_cast<std::size_t>(align) < sizeof(void*) ? sizeof(void*)
                                                                        : static_cast<std::size_t>(align);
  if (posix_memalign(&p, a, size == 0 ? 1 : size) != 0) return nullptr;
  return p;
}
}  // namespace

void* operator new(std::size_t size) {
  void* p = counted_new(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size) {
  void* p = counted_new(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_new(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  void* p = counted_aligned_new(size, align);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size, std::align_val_t align) {
  void* p = counted_aligned_new(size, align);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
