# Sourced by the checked-build scripts: any sanitizer report aborts the process that made it.
# Third-party libraries are not instrumented; the allocations they keep for the process's life
# (Mesa's llvmpipe, assimp, OpenMPI) are suppressed in scripts/lsan.supp.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
# LeakSanitizer stops every thread of a process (by ptrace) for its check at exit; Mesa's
# llvmpipe rasterizer and shader-cache threads, still alive in a test process that rendered,
# crashed its tracer once in CI ("Tracer caught signal 11"). The checked build renders in the
# calling thread and without the cache's thread (llvmpipe's pixels do not depend on its threads:
# platform-facts.md).
export LP_NUM_THREADS=0
export MESA_SHADER_CACHE_DISABLE=true
