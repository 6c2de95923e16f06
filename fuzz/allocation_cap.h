// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Replaces the global operator new/delete (include it in ONE translation unit of an executable):
// allocations above `allocation_cap` throw std::bad_alloc. Used by the fuzz target and by the test
// that replays the fuzz regressions, because CGAL's mesh readers allocate whatever an untrusted
// count asks for (fuzz/regressions/oom-*: a 40-byte file asks for 24 GB).

#ifndef DELAUNAY_MESH_FUZZ_ALLOCATION_CAP_H
#define DELAUNAY_MESH_FUZZ_ALLOCATION_CAP_H

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <new>

// Memory errors are still found: AddressSanitizer intercepts the malloc/free below.
static constexpr std::size_t allocation_cap = std::size_t(256) << 20;

static void* checked_allocation(std::size_t size)
{
  if(size > allocation_cap)
    throw std::bad_alloc();
  if(void* p = std::malloc(size ? size : 1))
    return p;
  throw std::bad_alloc();
}

static void* checked_aligned_allocation(std::size_t size, std::align_val_t alignment)
{
  if(size > allocation_cap)
    throw std::bad_alloc();
  const std::size_t a = (std::max)(static_cast<std::size_t>(alignment), sizeof(void*));
  void* p = nullptr;
  if(::posix_memalign(&p, a, size ? size : 1) == 0)
    return p;
  throw std::bad_alloc();
}

// Every replaceable form, so that no allocation of one form is freed by another.
void* operator new(std::size_t size) { return checked_allocation(size); }
void* operator new[](std::size_t size) { return checked_allocation(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
  try { return checked_allocation(size); } catch(...) { return nullptr; }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept
{
  try { return checked_allocation(size); } catch(...) { return nullptr; }
}
void* operator new(std::size_t size, std::align_val_t a) { return checked_aligned_allocation(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return checked_aligned_allocation(size, a); }
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept
{
  try { return checked_aligned_allocation(size, a); } catch(...) { return nullptr; }
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept
{
  try { return checked_aligned_allocation(size, a); } catch(...) { return nullptr; }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

#endif // DELAUNAY_MESH_FUZZ_ALLOCATION_CAP_H
