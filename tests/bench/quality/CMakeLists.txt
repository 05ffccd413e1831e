# handrig_quality: DFFD against linear blend skinning on the bundled hand (README.md, "DFFD against
# linear blend skinning"), and the tests of what it measures.
add_library(handrig_quality_measures STATIC measures.cpp crosstalk_report.cpp)
target_include_directories(handrig_quality_measures PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(handrig_quality_measures PUBLIC handrig_rig handrig_mesh handrig_dffd)

add_executable(handrig_quality quality_main.cpp)
target_link_libraries(handrig_quality PRIVATE handrig_quality_measures handrig_render handrig_view)
target_compile_definitions(handrig_quality PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(test_quality test_measures.cpp)
target_link_libraries(test_quality PRIVATE handrig_quality_measures GTest::gtest_main)
target_compile_definitions(test_quality PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_quality NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
