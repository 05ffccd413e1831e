configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/handrig/version.h @ONLY)

# Each folder of src/ is one library; sources are every .cpp in it.
function(handrig_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

handrig_library(handrig_dffd dffd)
target_link_libraries(handrig_dffd PRIVATE TBB::tbb Eigen3::Eigen)
handrig_use_cgal(handrig_dffd)

handrig_library(handrig_mesh mesh)
target_link_libraries(handrig_mesh PUBLIC handrig_dffd PRIVATE OpenMeshCore)
target_compile_definitions(handrig_mesh PRIVATE _USE_MATH_DEFINES)

handrig_library(handrig_rig rig)
target_link_libraries(handrig_rig PUBLIC handrig_dffd handrig_mesh PRIVATE nlohmann_json::nlohmann_json)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(handrig ${app_sources})
target_link_libraries(handrig PRIVATE handrig_rig handrig_mesh handrig_dffd)
set_target_properties(handrig PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
