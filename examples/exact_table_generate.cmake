# examples/exact_table_generate: writes include/capillary/laws/exact_table_data.hpp, the
# checked-in tables of laws::exact_table, from direct solves of capillary::meniscus (GSL).
# Built with `all` (so it keeps compiling), not run by the tests (the full grid takes minutes):
#   cmake --build BUILD --target exact_table_generate
#   BUILD/examples/exact_table_generate --jobs 2 --out include/capillary/laws/exact_table_data.hpp
if(TARGET capillary::meniscus)
  find_package(Threads REQUIRED)
  add_executable(exact_table_generate ${CMAKE_CURRENT_LIST_DIR}/exact_table_generate.cpp)
  target_link_libraries(exact_table_generate PRIVATE capillary::capillary capillary::meniscus Threads::Threads
                                                     capillary_project_flags)
  target_compile_definitions(exact_table_generate PRIVATE CAPILLARY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_features(exact_table_generate PRIVATE cxx_std_17)
endif()
