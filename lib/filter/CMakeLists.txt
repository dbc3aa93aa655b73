# filter/types.hpp is plain data (bounds, reference, state, the exact discretisation), used
# without the filters themselves; precision.hpp its tolerances (the loaders check the jerk bounds
# the filter resolves).
add_library(tss_filter_types INTERFACE)
tss_target_headers(tss_filter_types types.hpp precision.hpp)

add_library(tss_filter jerk_filter.cpp stopping.cpp velocity_guard.cpp zm2002_filter.cpp factory.cpp)
tss_target_headers(tss_filter)
target_link_libraries(tss_filter PUBLIC tss_filter_types)
# The fast path of JerkFilter repeats some expressions of the full decision and relies on
# both rounding alike: no contraction into fused multiply-adds (none is emitted for the
# default x86-64 target anyway, so the results are those of the plain build).
target_compile_options(tss_filter PRIVATE -ffp-contract=off)
# The proposed filter writes its state and memos and reads them back sample after sample; GCC's
# vectoriser packs pairs of doubles into 16-byte loads and stores that do not line up, and a load
# spanning two stores stalls store forwarding on every step (docs/filter.md#fast-path). Scalar
# code does the same operations, so the results are the same; the baseline (zm2002_filter.cpp)
# is compiled as before.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(jerk_filter.cpp stopping.cpp velocity_guard.cpp PROPERTIES COMPILE_OPTIONS
                              -fno-tree-slp-vectorize)
endif()
