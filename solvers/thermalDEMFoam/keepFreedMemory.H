/*---------------------------------------------------------------------------*\
    keepFreedMemory.H: make glibc keep the memory the solver frees for reuse.

    glibc gives the free memory at the top of its heap back to the system once
    more than M_TRIM_THRESHOLD of it is free, and serves large blocks (from
    M_MMAP_THRESHOLD, 128 kB at start) by mmap, unmapped again on free. Each
    PIMPLE iteration allocates and frees field temporaries of that size many
    times (a volVectorField of 5,400 cells is 130 kB), so every one came on
    fresh pages, zero-filled by the kernel at a page fault per 4 kB. On the
    bed of bench/vsDPMFoam (serial, 100 CFD steps) this took the fluid solve
    from 0.87 to 2.10 s, depending on which long-lived blocks happened to sit
    at the top of the heap. Freed memory now stays in the process: the peak
    resident set went from 132 to 137 MB there.
\*---------------------------------------------------------------------------*/

#if defined(__GLIBC__)
#include <malloc.h>
#endif

inline void keepFreedMemory()
{
#if defined(__GLIBC__)
    const int oneGiB = 1 << 30;
    mallopt(M_MMAP_THRESHOLD, oneGiB);  // blocks up to 1 GiB from the heap, not mmap
    mallopt(M_TRIM_THRESHOLD, oneGiB);  // keep up to 1 GiB free at the heap's top
#endif
}
