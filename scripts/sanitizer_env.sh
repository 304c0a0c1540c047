# Sourced by the checked-build scripts: any sanitizer report aborts the process that made it.
# Third-party libraries are not instrumented; the allocations they keep for the process's life
# (Mesa's llvmpipe, assimp, OpenMPI) are suppressed in scripts/lsan.supp.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
