include(GoogleTest)

# Test support: generators of point sets and meshes, and CGAL's reference functions behind a
# CGAL-free header (tests/support/cgal_reference.h), compiled once.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(handrig_test_support STATIC ${support_sources})
target_include_directories(handrig_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handrig_test_support PUBLIC handrig_dffd)
handrig_use_cgal(handrig_test_support)

# One GoogleTest binary per folder of tests/unit, mirroring src/, linked with that folder's library.
foreach(folder dffd mesh rig)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${folder}/*.cpp)
  if(sources)
    add_executable(test_${folder} ${sources})
    target_link_libraries(test_${folder} PRIVATE handrig_test_support handrig_${folder}
                          GTest::gtest_main GTest::gmock)
    target_compile_definitions(test_${folder} PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(test_${folder} NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# The command line, run as a user runs it.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(cli_sources)
  add_executable(test_cli ${cli_sources})
  target_link_libraries(test_cli PRIVATE handrig_test_support handrig_mesh GTest::gtest_main)
  target_compile_definitions(test_cli PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             HANDRIG_EXE="$<TARGET_FILE:handrig>")
  add_dependencies(test_cli handrig)
  gtest_discover_tests(test_cli NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

add_subdirectory(bench)
