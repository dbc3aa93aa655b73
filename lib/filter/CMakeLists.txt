add_library(tss_filter jerk_filter.cpp stopping.cpp velocity_guard.cpp zm2002_filter.cpp factory.cpp)
target_include_directories(tss_filter PUBLIC ${PROJECT_SOURCE_DIR}/lib)
# The fast path of JerkFilter repeats some expressions of the full decision and relies on
# both rounding alike: no contraction into fused multiply-adds (none is emitted for the
# default x86-64 target anyway, so the results are those of the plain build).
target_compile_options(tss_filter PRIVATE -ffp-contract=off)
