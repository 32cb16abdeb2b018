# bench/python_force.py's C++ side: the batch kernel on pairs read from a file (not in `all`;
# the script builds it).
add_executable(capillary_bench_python_kernel EXCLUDE_FROM_ALL python_force_kernel.cpp)
target_link_libraries(capillary_bench_python_kernel PRIVATE capillary::capillary capillary::simd
                                                            capillary_project_flags)
target_compile_features(capillary_bench_python_kernel PRIVATE cxx_std_17)
