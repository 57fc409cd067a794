#pragma once
// An array of trivially copyable T in memory mapped from the system (mmap) rather than taken
// from malloc. Its pages are backed only once written, so an array sized for the worst case
// costs what is used; and unmapping it leaves malloc alone. glibc raises its mmap threshold for
// the whole process when it frees a large block of its own, after which the process's growing
// vectors stay on the heap: the plot history of finlab-bench measured 20 % more resident memory
// per sample once averagers with 2 MB malloc'd buffers had come and gone. Neither the standard
// library nor Qt has such an allocation, hence these few lines. Under AddressSanitizer the array
// comes from operator new instead, so that an overrun meets its redzone.
#include <sys/mman.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace finlab {

template <class T>
class MappedArray {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_default_constructible_v<T>);

public:
    explicit MappedArray(std::size_t n) : size_(n)
    {
        if (n == 0 || n > std::numeric_limits<std::size_t>::max() / sizeof(T))
            throw std::bad_array_new_length();
#if defined(__SANITIZE_ADDRESS__)
        void* p = ::operator new(bytes());
#else
        void* p = mmap(nullptr, bytes(), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (p == MAP_FAILED)
            throw std::bad_alloc();
        madvise(p, bytes(), MADV_NOHUGEPAGE);  // a first write backs 4 kB, not 2 MB
#endif
        data_ = static_cast<T*>(p);
        std::uninitialized_default_construct_n(data_, size_);  // no code: T is trivial
    }
    ~MappedArray()
    {
        if (!data_)
            return;
#if defined(__SANITIZE_ADDRESS__)
        ::operator delete(data_);
#else
        munmap(data_, bytes());
#endif
    }
    MappedArray(const MappedArray&) = delete;
    MappedArray& operator=(const MappedArray&) = delete;
    MappedArray(MappedArray&& other) noexcept
        : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0))
    {
    }
    MappedArray& operator=(MappedArray&& other) noexcept
    {
        std::swap(data_, other.data_);
        std::swap(size_, other.size_);
        return *this;
    }

    T* get() const { return data_; }
    T& operator[](std::size_t i) const { return data_[i]; }
    std::size_t size() const { return size_; }

private:
    std::size_t bytes() const { return size_ * sizeof(T); }

    T* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace finlab
