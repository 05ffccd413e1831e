include(GoogleTest)

# Test support: generators of point sets and meshes, and CGAL's reference functions behind a
# CGAL-free header (tests/support/cgal_reference.h), compiled once.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(handrig_test_support STATIC ${support_sources})
target_include_directories(handrig_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handrig_test_support PUBLIC handrig_dffd handrig_rig PRIVATE TinyGLTF::TinyGLTF assimp::assimp)
handrig_use_cgal(handrig_test_support)

# One GoogleTest binary per folder of tests/unit, mirroring src/, linked with that folder's library.
foreach(folder dffd mesh rig view editor bake exchange quality)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${folder}/*.cpp)
  if(sources)
    add_executable(test_${folder} ${sources})
    target_link_libraries(test_${folder} PRIVATE handrig_test_support handrig_${folder}
                          GTest::gtest_main GTest::gmock)
    target_compile_definitions(test_${folder} PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(test_${folder} NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
# The auto-rig's targets are measured as `handrig quality` measures them.
if(TARGET test_rig)
  target_link_libraries(test_rig PRIVATE handrig_quality)
endif()
# The glTF export is read back with tinygltf and checked against the DFFD through the export glue.
if(TARGET test_exchange)
  target_link_libraries(test_exchange PRIVATE handrig_editor TinyGLTF::TinyGLTF Eigen3::Eigen)
endif()
if(TARGET test_bake)
  target_link_libraries(test_bake PRIVATE Eigen3::Eigen)
endif()

# Khronos' glTF validator (npm gltf-validator), installed by tools/bootstrap into the build folder;
# tools/validate_gltf.js runs it. The CLI tests use it on exported files.
set(HANDRIG_NPM_DIR ${PROJECT_BINARY_DIR}/npm)

# The command line, run as a user runs it.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(cli_sources)
  add_executable(test_cli ${cli_sources})
  target_link_libraries(test_cli PRIVATE handrig_test_support handrig_mesh GTest::gtest_main)
  target_compile_definitions(test_cli PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             HANDRIG_EXE="$<TARGET_FILE:handrig>" HANDRIG_NPM_DIR="${HANDRIG_NPM_DIR}")
  target_link_libraries(test_cli PRIVATE TinyGLTF::TinyGLTF Eigen3::Eigen nlohmann_json::nlohmann_json)
  add_dependencies(test_cli handrig)
  gtest_discover_tests(test_cli NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

add_subdirectory(bench)

# Render tests (tests/render): golden images and semantic checks, headless. ctest runs every test
# once per backend (prefix egl. and osmesa., HANDRIG_GL_BACKEND set accordingly) and the window
# tests again under xvfb-run. Goldens: tests/render/golden/NAME.png; HANDRIG_BLESS=1 re-blesses.
file(GLOB render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
if(render_test_sources)
  add_executable(test_render ${render_test_sources})
  target_link_libraries(test_render PRIVATE handrig_test_support handrig_render GTest::gtest_main)
  target_link_libraries(test_render PRIVATE handrig_rig handrig_ui)
  target_compile_definitions(test_render PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             HANDRIG_RENDER_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_failures")
  foreach(backend egl osmesa)
    gtest_discover_tests(test_render NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 TEST_PREFIX "${backend}."
                         TEST_LIST render_tests_${backend}
                         PROPERTIES TIMEOUT 300 ENVIRONMENT "HANDRIG_GL_BACKEND=${backend}")
  endforeach()
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME window.GlfwWindowUnderXvfb
             COMMAND ${XVFB_RUN} -a $<TARGET_FILE:test_render> --gtest_filter=GlfwWindow.*)
  endif()
endif()

# Window tests (tests/ui): the real editor under Xvfb, driven by xdotool (real X input), its saved
# rigs and screenshots checked; plus the start without a display. One ctest entry runs them all
# under xvfb-run (HANDRIG_UI_SHOTS=FOLDER keeps the screenshots).
file(GLOB ui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
find_program(XDOTOOL xdotool)
find_program(XVFB_RUN xvfb-run)
if(ui_test_sources)
  add_executable(test_ui ${ui_test_sources})
  target_link_libraries(test_ui PRIVATE handrig_test_support handrig_ui handrig_rig GTest::gtest_main GTest::gmock)
  target_compile_definitions(test_ui PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HANDRIG_EXE="$<TARGET_FILE:handrig>")
  add_dependencies(test_ui handrig)
  pkg_check_modules(test_imgui REQUIRED IMPORTED_TARGET imgui)  # test_pose_panel_window runs the panels headless
  target_link_libraries(test_ui PRIVATE PkgConfig::test_imgui)
  find_package(X11 REQUIRED)  # x_window_capture reads the window's pixels without an event
  target_link_libraries(test_ui PRIVATE X11::X11)
  if(XVFB_RUN AND XDOTOOL)
    # -noreset: Xvfb otherwise resets when its last client leaves (an editor that quit), and a test's
    # next xdotool call in that moment cannot open the display.
    # Keys and playback, fixes 7, 8, 9 and 11 of issue 19: their own entry (they are slow).
    set(ui_b_window_suites "TimelineWindow.*:RigEditsWindow.*:NavigationWindow.*")
    add_test(NAME ui.TimelineAndNavigationUnderXvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:test_ui> --gtest_filter=${ui_b_window_suites})
    set_tests_properties(ui.TimelineAndNavigationUnderXvfb PROPERTIES TIMEOUT 600)
    # The Pose panel, its library and mirror, the gizmo, and the labels at the default layout: most
    # open the bundled hand (slow under load).
    set(ui_pose_window_suites "Pose*Window.*:*OutlinerHandWindow.*")
    add_test(NAME ui.PoseAndLabelsUnderXvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:test_ui> --gtest_filter=${ui_pose_window_suites})
    set_tests_properties(ui.PoseAndLabelsUnderXvfb PROPERTIES TIMEOUT 1200)
    # WorkspaceInput needs no display and runs on its own below (its auto-rig of the bundled hand is long).
    add_test(NAME ui.EditorWindowUnderXvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:test_ui> --gtest_filter=-WorkspaceInput.*:StatusWindow.*:SelectionWindow.*:${ui_b_window_suites}:${ui_pose_window_suites})
    set_tests_properties(ui.EditorWindowUnderXvfb PROPERTIES TIMEOUT 600)
    # Issue 19's fixes 1-4 and 6 in the window (test_status_window.cpp, test_selection_window.cpp).
    foreach(suite StatusWindow SelectionWindow)
      add_test(NAME ui.${suite}UnderXvfb
               COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:test_ui> --gtest_filter=${suite}.*)
      set_tests_properties(ui.${suite}UnderXvfb PROPERTIES TIMEOUT 600)
    endforeach()
  endif()
  add_test(NAME ui.StartWithoutDisplay COMMAND $<TARGET_FILE:test_ui> --gtest_filter=StartWithoutDisplay.*)
  add_test(NAME ui.BackgroundWork COMMAND $<TARGET_FILE:test_ui> --gtest_filter=BackgroundWork.*)
  add_test(NAME ui.ExportWork COMMAND $<TARGET_FILE:test_ui> --gtest_filter=ExportWork.*)
  add_test(NAME ui.WorkspaceInput COMMAND $<TARGET_FILE:test_ui> --gtest_filter=WorkspaceInput.*)
  add_test(NAME ui.UserSettings COMMAND $<TARGET_FILE:test_ui> --gtest_filter=UserSettings.*)
endif()
