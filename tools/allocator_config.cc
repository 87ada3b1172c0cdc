// surfcap's allocator settings, read by jemalloc when the program starts (jemalloc's documented
// `malloc_conf` symbol; the environment variable MALLOC_CONF overrides it, e.g. MALLOC_CONF=thp:default).
//
// thp:always asks the kernel for transparent huge pages (madvise(MADV_HUGEPAGE)) on every region
// jemalloc maps. surfcap touches ~1 KB of fresh memory per vertex, and on virtual machines a 4 KB page
// fault costs ~11 us: without huge pages `surfcap bench` at 10^6 vertices on 2 threads took 8.5 s
// instead of 6.2 s (tests/benchmarks/README.md, Memory).
extern "C" {
const char* malloc_conf = "thp:always,metadata_thp:always";
}
