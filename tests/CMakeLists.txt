# Tests. Every kind is found by file name, so adding a test is adding a file:
#   unit/test_<module>.c   cmocka program, label "unit"
#   cli/<name>.sh          CLI test with golden outputs, label "cli"
#   oracle/<name>.sh       checks against independent programs (fuzzylite), label "oracle"
#   fuzz/fuzz_<parser>.c   libFuzzer harness; without FFACE_FUZZ its corpus is replayed as a test
#   bench/bench_<name>.c   benchmark programs (built, never run as tests)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

set(FFACE_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus")
set(FFACE_TEST_ENV
  "FUZZYFACE_DATADIR=${PROJECT_SOURCE_DIR}"
  "FFACE_SRC=${PROJECT_SOURCE_DIR}"
  "FFACE_CORPUS=${FFACE_CORPUS_DIR}"
  "FFACE_BIN=$<TARGET_FILE:fuzzyface-cli>"
  "FFACE_BUILD=${PROJECT_BINARY_DIR}")

function(fface_test_props name label)
  set_tests_properties(${name} PROPERTIES LABELS ${label} ENVIRONMENT "${FFACE_TEST_ENV}" SKIP_RETURN_CODE 77
                       TIMEOUT 600)
endfunction()

# Programs named *anim* / *render* test a consumer library and link it (test_anim_head, fuzz_apml...).
function(fface_link_consumer name)
  if(name MATCHES "anim|apml|speech|lips")
    target_link_libraries(${name} PRIVATE fuzzyface-anim PkgConfig::SNDFILE)
  endif()
  if(name MATCHES "render")
    target_link_libraries(${name} PRIVATE fuzzyface-render PkgConfig::CAIRO)
  endif()
endfunction()

add_library(fface_testutil STATIC testutil.c)
target_link_libraries(fface_testutil PUBLIC fuzzyface PkgConfig::CMOCKA fface_flags)
target_include_directories(fface_testutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libfuzzyface/src)

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.c)
foreach(src ${unit_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fface_testutil PkgConfig::JANSSON GSL::gsl LibXml2::LibXml2 m)
  fface_link_consumer(${name})
  add_test(NAME unit.${name} COMMAND ${name})
  fface_test_props(unit.${name} unit)
endforeach()

file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
list(FILTER cli_tests EXCLUDE REGEX "/lib\\.sh$")
foreach(script ${cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script})
  fface_test_props(cli.${name} cli)
endforeach()

file(GLOB oracle_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/*.sh)
foreach(script ${oracle_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME oracle.${name} COMMAND bash ${script})
  fface_test_props(oracle.${name} oracle)
endforeach()

file(GLOB oracle_programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/*.c)
foreach(src ${oracle_programs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fuzzyface fface_flags GSL::gsl m)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libfuzzyface/src)
endforeach()

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.c)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" parser ${name})
  if(FFACE_FUZZ)
    add_executable(${name} ${src})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    # Replay the seed corpus and the crash regressions through the harness, as a plain test.
    add_executable(${name} ${src} fuzz/replay_main.c)
  endif()
  target_link_libraries(${name} PRIVATE fuzzyface fface_flags PkgConfig::JANSSON LibXml2::LibXml2 m)
  fface_link_consumer(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libfuzzyface/src)
  if(NOT FFACE_FUZZ)
    add_test(NAME fuzz.${parser}.replay COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${parser})
    fface_test_props(fuzz.${parser}.replay unit)
  endif()
endforeach()

if(FFACE_BENCH)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.c)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE fuzzyface fface_flags GSL::gsl PkgConfig::JANSSON m)
    fface_link_consumer(${name})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libfuzzyface/src)
    if(FFACE_OPENMP AND OpenMP_C_FOUND)
      target_link_libraries(${name} PRIVATE OpenMP::OpenMP_C)
      target_compile_definitions(${name} PRIVATE FFACE_HAVE_OPENMP=1)
    endif()
  endforeach()
endif()
