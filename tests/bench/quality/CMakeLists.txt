# handrig_quality: DFFD against linear blend skinning on the bundled hand (README.md here).
add_executable(handrig_quality quality_main.cpp measures.cpp crosstalk_report.cpp)
target_include_directories(handrig_quality PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(handrig_quality PRIVATE handrig_rig handrig_render handrig_view handrig_mesh handrig_dffd)
target_compile_definitions(handrig_quality PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
