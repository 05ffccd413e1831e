# Fuzz targets, one per reader (issue 17). tests/fuzz/fuzz_NAME.cpp defines LLVMFuzzerTestOneInput;
# each line of handrig_fuzz_targets gives NAME, the library it links and its seed files (globs
# under tests/data, or assets/ with ../../assets/). To add a target: write fuzz_NAME.cpp and add
# one line here.
#
# - Normal build: each target is linked with standalone_driver.cpp and registered with ctest as
#   fuzz.NAME: the seeds, then mutated inputs for a few seconds (bounded by runs too).
# - -DHANDRIG_FUZZ=ON with clang (CXX=clang++): libFuzzer with AddressSanitizer and
#   UndefinedBehaviorSanitizer; run build-fuzz/tests/fuzz/fuzz_NAME CORPUS_DIR SEED_DIR (README).
set(handrig_fuzz_targets
  "obj       handrig_mesh    meshes/*.obj rigs/*.obj jobs/*.obj"
  "off       handrig_mesh    meshes/*.off"
  "ply       handrig_mesh    meshes/*.ply"
  "stl       handrig_mesh    meshes/*.stl"
  "rig       handrig_rig     rigs/*.rig.json rigs/bad/*.rig.json"
  "pose      handrig_rig     poses/*.pose.json"
  "skeleton  handrig_rig     rigs/*.skeleton.json ../../assets/*.skeleton.json"
  "job       handrig_rig     jobs/*.job.json"
  "animation handrig_rig     animations/*.anim.json"
  "gltf      handrig_exchange meshes/*.glb"
  "fbx       handrig_exchange meshes/*.fbx"
  "script    handrig_editor  scripts/*.txt"
)
set(HANDRIG_FUZZ_SECONDS 3 CACHE STRING "Seconds each fuzz.NAME ctest test mutates inputs for")
set(HANDRIG_FUZZ_RUNS 3000 CACHE STRING "Most inputs each fuzz.NAME ctest test runs")

foreach(entry IN LISTS handrig_fuzz_targets)
  separate_arguments(words UNIX_COMMAND "${entry}")
  list(POP_FRONT words name library)
  set(seeds)
  foreach(pattern IN LISTS words)
    file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/${pattern})
    list(APPEND seeds ${found})
  endforeach()
  set(target fuzz_${name})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE ${library})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(HANDRIG_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # The seed corpus, one folder per target, for libFuzzer's command line.
    set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
    file(MAKE_DIRECTORY ${seed_dir})
    foreach(seed IN LISTS seeds)
      file(COPY ${seed} DESTINATION ${seed_dir})
    endforeach()
  else()
    target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/standalone_driver.cpp)
    if(BUILD_TESTING)
      add_test(NAME fuzz.${name} COMMAND ${target} --seconds ${HANDRIG_FUZZ_SECONDS} --runs ${HANDRIG_FUZZ_RUNS} ${seeds})
      set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 120)
    endif()
  endif()
endforeach()
