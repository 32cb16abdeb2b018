# Eigen batch math traits (include/capillary/simd/eigen.hpp).
if(TARGET capillary::simd)
  capillary_add_catch_test(simd_tests LIGHT SOURCES eigen.test.cpp LIBS capillary::simd)
endif()
