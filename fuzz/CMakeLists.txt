# libFuzzer targets (docs/fuzzing.md): the case reader and the checkpoint reader, each a CTest
# test with label "fuzz" that replays the committed corpus, and one that runs a bounded campaign
# over a copy of it (the repository's corpus is never written). Built by the sanitize preset,
# which sets SEICHE_BUILD_FUZZERS and compiles everything with ASan and UBSan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SEICHE_BUILD_FUZZERS needs clang (libFuzzer, -fsanitize=fuzzer): use the sanitize preset")
endif()

# Coverage feedback (-fsanitize=fuzzer-no-link) from the sources of the library that the fuzzers
# reach: the readers, the schema, expressions, errors, the particle estimate. Not the rest of
# seiche_core: the fuzzers never run its solvers, whose loops the instrumentation (a counter per
# edge, a call per integer comparison) would slow in the sanitized physics tests for nothing
# (with it, and -O1, they took 2.4 times the CPU time: docs/fuzzing.md).
# Executables other than the fuzzers (the tests) link these objects too: the sanitizer runtimes
# define the coverage callbacks that libFuzzer defines in the fuzzers. A new fuzzer of other code
# adds its sources here.
set(SEICHE_FUZZED_SOURCES
  seiche/core/error.cpp
  seiche/io/case_schema.cpp
  seiche/io/case_reader.cpp
  seiche/io/expression.cpp
  seiche/io/checkpoint.cpp
  seiche/geometry/particle_estimate.cpp)
list(TRANSFORM SEICHE_FUZZED_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/)
foreach(f ${SEICHE_FUZZED_SOURCES})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "fuzz/CMakeLists.txt: ${f} is gone: update SEICHE_FUZZED_SOURCES")
  endif()
endforeach()
set_property(SOURCE ${SEICHE_FUZZED_SOURCES} TARGET_DIRECTORY seiche_core APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

function(seiche_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE seiche_core seiche_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

seiche_fuzzer(case_reader_fuzzer case_reader_fuzzer.cpp)
seiche_fuzzer(checkpoint_fuzzer checkpoint_fuzzer.cpp)
# The XXH3-64 the checkpoint fuzzer appends to each input (Debian's libxxhash).
if(NOT TARGET PkgConfig::XXHASH)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
endif()
target_link_libraries(checkpoint_fuzzer PRIVATE PkgConfig::XXHASH)

# Real checkpoint bodies of the present format, written before each checkpoint campaign.
add_executable(checkpoint_seeds checkpoint_seeds.cpp)
target_link_libraries(checkpoint_seeds PRIVATE seiche_core seiche_warnings)

set(SEICHE_FUZZ_TIME 60 CACHE STRING "Seconds of each fuzzer's campaign in its CTest test (fuzz.*.campaign)")
set(FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(FUZZ_FINDINGS ${CMAKE_CURRENT_BINARY_DIR}/findings)

# seiche_fuzz_tests(NAME FUZZER [DICT file] [SEEDS target])
function(seiche_fuzz_tests name fuzzer)
  cmake_parse_arguments(F "" "DICT;SEEDS" "" ${ARGN})
  set(args -DFUZZER=$<TARGET_FILE:${fuzzer}> -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
      -DFINDINGS=${FUZZ_FINDINGS})
  if(F_DICT)
    list(APPEND args -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/${F_DICT})
  endif()
  # Replays every committed input once: a fixed bug stays fixed.
  add_test(NAME fuzz.${name}.replay
           COMMAND ${CMAKE_COMMAND} ${args} -DMODE=replay -DWORK=${FUZZ_WORK}/${name}.replay
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  if(F_SEEDS)
    list(APPEND args -DSEEDS=$<TARGET_FILE:${F_SEEDS}>)
  endif()
  add_test(NAME fuzz.${name}.campaign
           COMMAND ${CMAKE_COMMAND} ${args} -DMODE=campaign -DTIME=${SEICHE_FUZZ_TIME}
                   -DWORK=${FUZZ_WORK}/${name}.campaign -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz TIMEOUT 300)
  math(EXPR campaign_timeout "${SEICHE_FUZZ_TIME} + 240")
  set_tests_properties(fuzz.${name}.campaign PROPERTIES LABELS fuzz TIMEOUT ${campaign_timeout})
endfunction()

seiche_fuzz_tests(case_reader case_reader_fuzzer DICT case_reader.dict)
seiche_fuzz_tests(checkpoint checkpoint_fuzzer SEEDS checkpoint_seeds)
