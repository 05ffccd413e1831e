# handrig_bench: Google Benchmark executable comparing handrig's freeze and deform with CGAL's Sibson
# coordinates and with linear blend skinning (README.md here). ctest runs it once on a small scene
# so it keeps building and running; it never checks timings.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(handrig_bench ${bench_sources})
target_include_directories(handrig_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(handrig_bench PRIVATE benchmark::benchmark handrig_test_support handrig_dffd handrig_mesh
                      TBB::tbb)
# bench_frame.cpp: frames of the bundled hand through the renderer, offscreen.
target_link_libraries(handrig_bench PRIVATE handrig_render handrig_rig handrig_ui)
target_compile_definitions(handrig_bench PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME bench_smoke COMMAND handrig_bench --benchmark_min_time=0.01 --hands=0)
set_tests_properties(bench_smoke PROPERTIES ENVIRONMENT HANDRIG_BENCH_VERTICES=5000 TIMEOUT 600 LABELS bench)
add_subdirectory(family)
