# Compile-time checks (static_assert on sizes, triviality and result types of every law for
# every policy) plus the runtime batch-vs-scalar lane check. Needs Boost (si<double>) and
# Eigen (raw<batch<8>>).
if(TARGET capillary::units AND TARGET capillary::simd)
  capillary_add_catch_test(static_tests LIGHT SOURCES units_static.test.cpp LIBS capillary::units capillary::simd)
endif()
