# Fuzz targets (docs/reliability.md): each fuzz_<target>.cpp defines
# LLVMFuzzerTestOneInput. Here they are built with replay_main.cpp and run
# over their shipped corpora (corpus/<target>/, with every input a fuzzing
# run found a crash on kept there) as ctest "fuzz: <target> corpus";
# tools/fuzz.sh TARGET SECONDS builds them with clang's libFuzzer
# (-DIMANAV_LIBFUZZER=ON) and searches.
option(IMANAV_LIBFUZZER "build the fuzz targets with clang's -fsanitize=fuzzer (tools/fuzz.sh)" OFF)

set(imanav_fuzz_targets
  "expression|imanav::core"
  "graph_yaml|imanav::core"
  "data_readers|imanav::io"
  "calibration_session|imanav::calibration"
  "dds_codec|imanav::dds")

foreach(entry ${imanav_fuzz_targets})
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 target)
  list(GET parts 1 library)
  if(IMANAV_LIBFUZZER)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp replay_main.cpp)
    add_test(NAME "fuzz: ${target} corpus"
             COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties("fuzz: ${target} corpus" PROPERTIES PASS_REGULAR_EXPRESSION "no finding")
  endif()
  target_link_libraries(fuzz_${target} PRIVATE ${library})
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
