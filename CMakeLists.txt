cmake_minimum_required(VERSION 3.22)
project(handrig VERSION 0.1.0 LANGUAGES CXX)

# handrig: a DFFD hand-rigging editor. One library target per folder of src/, the exe `handrig`.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(HANDRIG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The fuzz targets (tests/fuzz) as libFuzzer binaries, everything built with ASan and UBSan; needs
# clang (CXX=clang++-14 or clang++). Build only the targets: cmake --build build-fuzz --target fuzz_obj ...
option(HANDRIG_FUZZ "Build the fuzz targets with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer (clang)" OFF)
if(HANDRIG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HANDRIG_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HANDRIG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)  # designated initialisers omit fields on purpose

include(CTest)  # before CGAL, whose config would otherwise leave BUILD_TESTING off

find_package(CGAL 5.5 REQUIRED)
find_package(OpenMesh REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# GLM: the vector and matrix types of every layer. Default-constructed vectors are zero and matrices
# the identity (GLM_FORCE_CTOR_INIT), in every translation unit alike.
find_package(glm REQUIRED CONFIG)
add_compile_definitions(GLM_FORCE_CTOR_INIT)
find_package(Threads REQUIRED)
# glTF (tinygltf, Debian's shared library) and FBX/Collada (Assimp): only src/exchange and the tests' support.
find_package(TinyGLTF REQUIRED)
find_package(assimp REQUIRED)
# Rendering: libEGL only (GL itself comes through a glad loader per context, never libGL), GLFW for
# the window, stb for PNG (pkg-config), and glad 2's generator to write the loader at build time.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)
find_program(GLAD_GENERATOR glad REQUIRED)

# CGAL is only used inside a few .cpp files (triangulation, spatial index); its headers never
# appear in ours. This helper marks such targets.
function(handrig_use_cgal target)
  target_link_libraries(${target} PRIVATE CGAL::CGAL)
  target_compile_definitions(${target} PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK)
endfunction()

add_subdirectory(src)

# `cmake --install`: the executable, and the bundled hand where bundled_rig.cpp looks for it.
install(TARGETS handrig RUNTIME DESTINATION bin)
install(FILES assets/hand.rig.json assets/hand.obj assets/hand.skeleton.json DESTINATION share/handrig/assets)

if(BUILD_TESTING OR HANDRIG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()
