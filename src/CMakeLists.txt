configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/handrig/version.h @ONLY)

# Each folder of src/ is one library; sources are every .cpp in it. Layers never point back up:
# app -> ui -> {editor, render}; editor -> {rig, view, exchange, bake}; exchange -> {rig, mesh};
# quality -> {rig, mesh}; bake -> rig; rig -> {dffd, mesh}; view -> mesh; render -> {view, mesh}.
function(handrig_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

handrig_library(handrig_dffd dffd)
target_link_libraries(handrig_dffd PUBLIC glm::glm PRIVATE TBB::tbb Eigen3::Eigen)
handrig_use_cgal(handrig_dffd)

handrig_library(handrig_mesh mesh)
target_link_libraries(handrig_mesh PUBLIC handrig_dffd PRIVATE OpenMeshCore TBB::tbb)
target_compile_definitions(handrig_mesh PRIVATE _USE_MATH_DEFINES)
handrig_use_cgal(handrig_mesh)

handrig_library(handrig_rig rig)
target_link_libraries(handrig_rig PUBLIC handrig_dffd handrig_mesh PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen TBB::tbb)

# What engines run, fitted to the DFFD: LBS weights and pose correctives.
handrig_library(handrig_bake bake)
target_link_libraries(handrig_bake PUBLIC handrig_rig PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)

# glTF 2.0 and FBX/Collada import and export; tinygltf and Assimp only inside its .cpp files.
handrig_library(handrig_exchange exchange)
target_link_libraries(handrig_exchange PUBLIC handrig_rig handrig_mesh PRIVATE TinyGLTF::TinyGLTF assimp::assimp nlohmann_json::nlohmann_json)

# handrig quality's measures, baselines (LBS, DQS) and report: quality -> {rig, mesh}.
handrig_library(handrig_quality quality)
target_link_libraries(handrig_quality PUBLIC handrig_rig handrig_mesh PRIVATE nlohmann_json::nlohmann_json)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(handrig ${app_sources})
target_link_libraries(handrig PRIVATE handrig_exchange handrig_rig handrig_mesh handrig_dffd)
target_link_libraries(handrig PRIVATE handrig_quality)
set_target_properties(handrig PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The last place bundled_rig.cpp looks: the source tree, for a build folder outside it.
target_compile_definitions(handrig PRIVATE HANDRIG_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")

handrig_library(handrig_view view)
target_link_libraries(handrig_view PUBLIC handrig_mesh)
handrig_use_cgal(handrig_view)

# The editor's model (state, commands, undo, scripting): no GL, no window.
handrig_library(handrig_editor editor)
target_link_libraries(handrig_editor PUBLIC handrig_rig handrig_view handrig_bake handrig_exchange)
target_link_libraries(handrig PRIVATE handrig_editor)

# The renderer. GL functions come from a glad 2 loader generated here (GL 3.3 core, one function
# table per context: --mx), compiled as C++; the shaders are embedded from shaders/ into a
# generated .cpp. Only libEGL, GLFW and stb are linked: never libGL (see render/osmesa_context.h).
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
  COMMAND ${GLAD_GENERATOR} --api gl:core=3.3 --extensions "" --out-path ${glad_dir} --reproducible --quiet c --mx
  COMMENT "Generating the glad loader for OpenGL 3.3 core" VERBATIM)
set_source_files_properties(${glad_dir}/src/gl.c PROPERTIES LANGUAGE CXX)
file(GLOB shader_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.geom ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(embedded_shaders ${CMAKE_CURRENT_BINARY_DIR}/render/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded_shaders}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${embedded_shaders}
          -P ${PROJECT_SOURCE_DIR}/shaders/embed_shaders.cmake
  DEPENDS ${shader_files} ${PROJECT_SOURCE_DIR}/shaders/embed_shaders.cmake
  COMMENT "Embedding shaders/" VERBATIM)
handrig_library(handrig_render render)
target_sources(handrig_render PRIVATE ${glad_dir}/src/gl.c ${embedded_shaders})
target_include_directories(handrig_render PUBLIC ${glad_dir}/include)
target_link_libraries(handrig_render PUBLIC handrig_view handrig_mesh
                      PRIVATE OpenGL::EGL glfw PkgConfig::stb TBB::tbb ${CMAKE_DL_LIBS})

# The rig's picture (rig -> render::Scene), the editor window and its Dear ImGui panels. ImGui
# comes through pkg-config; its GLFW and OpenGL 3 backends ship as sources in libimgui-dev and are
# compiled here (the OpenGL 3 backend loads GL with its own loader, which dlopens libGL.so.1: only
# for the window, a real GLFW context).
pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)
find_file(IMGUI_IMPL_GLFW_SOURCE imgui_impl_glfw.cpp PATHS /usr/share/doc/libimgui-dev/examples/backends REQUIRED NO_DEFAULT_PATH)
find_file(IMGUI_IMPL_OPENGL3_SOURCE imgui_impl_opengl3.cpp PATHS /usr/share/doc/libimgui-dev/examples/backends REQUIRED NO_DEFAULT_PATH)
find_path(IMGUI_BACKENDS_INCLUDE_DIR imgui_impl_glfw.h PATHS /usr/include/imgui/backends REQUIRED NO_DEFAULT_PATH)
set_source_files_properties(${IMGUI_IMPL_GLFW_SOURCE} ${IMGUI_IMPL_OPENGL3_SOURCE} PROPERTIES COMPILE_OPTIONS "-w")
handrig_library(handrig_ui ui)
target_sources(handrig_ui PRIVATE ${IMGUI_IMPL_GLFW_SOURCE} ${IMGUI_IMPL_OPENGL3_SOURCE})
target_include_directories(handrig_ui PRIVATE ${IMGUI_BACKENDS_INCLUDE_DIR})
target_link_libraries(handrig_ui PUBLIC handrig_rig handrig_render handrig_view handrig_editor
                      PRIVATE PkgConfig::imgui glfw ${CMAKE_DL_LIBS})
target_link_libraries(handrig PRIVATE handrig_ui)
