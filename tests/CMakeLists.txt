# Tests. Unit programs mirror the library's tree and link by folder:
#   unit/core/test_<module>.c     cmocka program on the core, label "unit"
#   unit/anim/test_<name>.c       the same on fuzzyface-anim (linked with it)
#   unit/render/test_<name>.c     the same on fuzzyface-render
#   unit/tools/test_<name>.c      the command's shared code (tools/common) that is not a command
#   unit/oom/test_oom_<part>.c    allocation-failure injection on a part (core, anim, render): the
#                                 allocators wrapped at link time (oom.h), label "unit"
#   abi/<name>.sh                 checks of the built libraries (exports), label "unit"
#   cli/<name>.sh                 CLI test with golden outputs, label "cli" (needs the command)
#   oracle/<name>.sh              checks against independent programs (fuzzylite), label "oracle"
#   fuzz/fuzz_<parser>.c          libFuzzer harness; without FFACE_FUZZ its corpus is replayed as a test
#                                 (label "unit"); with FFACE_FUZZ it is fuzzed for FFACE_FUZZ_SECONDS
#                                 from a copy of that corpus (fuzz/run.sh, label "fuzz"; the target
#                                 fuzz-harnesses builds them all)
#   bench/bench_<name>.c          benchmark programs (built, never run as tests)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

set(FFACE_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus")
set(FFACE_TEST_ENV
  "FUZZYFACE_DATADIR=${PROJECT_SOURCE_DIR}"
  "FFACE_SRC=${PROJECT_SOURCE_DIR}"
  "FFACE_CORPUS=${FFACE_CORPUS_DIR}"
  "FFACE_BIN=$<$<TARGET_EXISTS:fuzzyface-cli>:$<TARGET_FILE:fuzzyface-cli>>"
  "FFACE_BUILD=${PROJECT_BINARY_DIR}")

function(fface_test_props name label)
  set_tests_properties(${name} PROPERTIES LABELS ${label} ENVIRONMENT "${FFACE_TEST_ENV}" SKIP_RETURN_CODE 77
                       TIMEOUT 600)
endfunction()

# The consumer library a test program needs: "anim", "render", "tools" (the command's shared code that
# a harness covers, with jansson) or "" (the core alone).
function(fface_link_consumer name consumer)
  if(consumer STREQUAL "tools")
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tools/common/complex_json.c)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tools)
    target_link_libraries(${name} PRIVATE PkgConfig::JANSSON)
  elseif(consumer STREQUAL "anim")
    target_link_libraries(${name} PRIVATE fuzzyface-anim PkgConfig::SNDFILE)
  elseif(consumer STREQUAL "render")
    target_link_libraries(${name} PRIVATE fuzzyface-render PkgConfig::CAIRO)
  endif()
endfunction()

# Which parts were built: the core always, the consumers and the command as configured.
set(FFACE_PARTS core)
if(FFACE_BUILD_ANIM)
  list(APPEND FFACE_PARTS anim)
endif()
if(FFACE_BUILD_RENDER)
  list(APPEND FFACE_PARTS render)
endif()
if(FFACE_BUILD_TOOLS)
  list(APPEND FFACE_PARTS tools)
endif()

add_library(fface_testutil STATIC testutil.c)
target_link_libraries(fface_testutil PUBLIC fuzzyface PkgConfig::CMOCKA fface_flags)
target_include_directories(fface_testutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libfuzzyface/src)

foreach(part ${FFACE_PARTS})
  file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${part}/test_*.c)
  set(consumer ${part})
  if(part STREQUAL "core")
    set(consumer "")
  endif()
  foreach(src ${unit_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE fface_testutil GSL::gsl LibXml2::LibXml2 m)
    fface_link_consumer(${name} "${consumer}")
    add_test(NAME unit.${name} COMMAND ${name})
    fface_test_props(unit.${name} unit)
  endforeach()
endforeach()

# Allocation-failure injection (unit/oom/oom.h): unit/oom/test_oom_<part>.c for each part built,
# linked with oom.c and with the allocators the library calls wrapped (-Wl,--wrap: every call of
# the static libraries' code goes to oom.c's __wrap_ functions), label "unit".
set(FFACE_OOM_WRAPPED malloc calloc realloc strdup gsl_vector_alloc gsl_vector_calloc gsl_matrix_alloc
    gsl_matrix_calloc gsl_rng_alloc gsl_root_fsolver_alloc gsl_multimin_fminimizer_alloc gsl_filter_median_alloc
    gsl_filter_gaussian_alloc)
list(TRANSFORM FFACE_OOM_WRAPPED PREPEND "LINKER:--wrap=")
foreach(part ${FFACE_PARTS})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/unit/oom/test_oom_${part}.c)
  if(NOT EXISTS ${src})
    continue()
  endif()
  set(consumer ${part})
  if(part STREQUAL "core")
    set(consumer "")
  endif()
  add_executable(test_oom_${part} ${src} unit/oom/oom.c)
  target_link_libraries(test_oom_${part} PRIVATE fface_testutil GSL::gsl LibXml2::LibXml2 m)
  target_include_directories(test_oom_${part} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/oom)
  target_link_options(test_oom_${part} PRIVATE ${FFACE_OOM_WRAPPED})
  fface_link_consumer(test_oom_${part} "${consumer}")
  if(part STREQUAL "render")   # the rig's JSON: jansson's allocator is the test's too
    target_link_libraries(test_oom_${part} PRIVATE PkgConfig::JANSSON)
  endif()
  add_test(NAME unit.test_oom_${part} COMMAND test_oom_${part})
  fface_test_props(unit.test_oom_${part} unit)
  # what libxml2 itself leaks when its own allocations fail (unit/oom/lsan.supp says which)
  set_property(TEST unit.test_oom_${part} APPEND PROPERTY ENVIRONMENT
               "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/unit/oom/lsan.supp")
endforeach()

# The shared library exports exactly what the public headers declare.
add_test(NAME abi.exports COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/abi/exports.sh
         $<TARGET_FILE:fuzzyface_shared> ${PROJECT_SOURCE_DIR}/libfuzzyface/include/fuzzyface)
fface_test_props(abi.exports unit)

# The CLI and oracle scripts run the command.
if(FFACE_BUILD_TOOLS)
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
endif()

file(GLOB oracle_programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/*.c)
foreach(src ${oracle_programs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fuzzyface fface_flags GSL::gsl m)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libfuzzyface/src)
endforeach()

# The in-memory animation path that cli/animate.sh compares the command's streamed outputs with.
if(FFACE_BUILD_ANIM AND FFACE_BUILD_TOOLS)
  add_executable(animate_inmemory cli/animate_inmemory.c)
  target_link_libraries(animate_inmemory PRIVATE fuzzyface fface_flags GSL::gsl LibXml2::LibXml2 m)
  fface_link_consumer(animate_inmemory anim)
  add_executable(json_redump cli/json_redump.c)
  target_link_libraries(json_redump PRIVATE fface_flags PkgConfig::JANSSON)
endif()

# The fuzz harnesses and benchmarks of a consumer library.
foreach(name fuzz_anim_gaze fuzz_anim_lexicon fuzz_anim_timing fuzz_anim_fml fuzz_anim_bml fuzz_apml fuzz_lips bench_anim bench_animate
             bench_speech)
  set(FFACE_CONSUMER_OF_${name} anim)
endforeach()
foreach(name fuzz_render_mesh bench_render)
  set(FFACE_CONSUMER_OF_${name} render)
endforeach()
set(FFACE_CONSUMER_OF_fuzz_complex_json tools)
set(FFACE_CONSUMER_OF_fuzz_analysis_json tools)   # a reader of the tools (jansson), not of the library

if(FFACE_FUZZ)
  set(FFACE_FUZZ_SECONDS 10 CACHE STRING "FFACE_FUZZ: how long each harness's test fuzzes (libFuzzer -max_total_time)")
  set(FFACE_FUZZ_SEED 1 CACHE STRING "FFACE_FUZZ: libFuzzer's -seed in those tests")
  add_custom_target(fuzz-harnesses)
endif()
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.c)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  if(DEFINED FFACE_CONSUMER_OF_${name} AND NOT FFACE_CONSUMER_OF_${name} IN_LIST FFACE_PARTS)
    continue()
  endif()
  string(REGEX REPLACE "^fuzz_" "" parser ${name})
  if(FFACE_FUZZ)
    add_executable(${name} ${src})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    # Replay the seed corpus and the crash regressions through the harness, as a plain test.
    add_executable(${name} ${src} fuzz/replay_main.c)
  endif()
  target_link_libraries(${name} PRIVATE fuzzyface fface_flags LibXml2::LibXml2 m)
  fface_link_consumer(${name} "${FFACE_CONSUMER_OF_${name}}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libfuzzyface/src)
  if(name STREQUAL "fuzz_analysis_json")
    # A reader of the tools (jansson), not of the library.
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tools/common/analysis_json.c)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tools)
    target_link_libraries(${name} PRIVATE PkgConfig::JANSSON)
  endif()
  if(FFACE_FUZZ)
    add_dependencies(fuzz-harnesses ${name})
    add_test(NAME fuzz.${parser}.run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh $<TARGET_FILE:${name}>
             ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${parser} ${CMAKE_CURRENT_BINARY_DIR}/fuzz-runs/${parser}
             ${FFACE_FUZZ_SECONDS} ${FFACE_FUZZ_SEED})
    fface_test_props(fuzz.${parser}.run fuzz)
  else()
    add_test(NAME fuzz.${parser}.replay COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${parser})
    fface_test_props(fuzz.${parser}.replay unit)
  endif()
endforeach()

if(FFACE_BENCH)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.c)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    if(DEFINED FFACE_CONSUMER_OF_${name} AND NOT FFACE_CONSUMER_OF_${name} IN_LIST FFACE_PARTS)
      continue()
    endif()
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE fuzzyface fface_flags GSL::gsl m)
    fface_link_consumer(${name} "${FFACE_CONSUMER_OF_${name}}")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libfuzzyface/src)
    if(FFACE_OPENMP AND OpenMP_C_FOUND)
      target_link_libraries(${name} PRIVATE OpenMP::OpenMP_C)
      target_compile_definitions(${name} PRIVATE FFACE_HAVE_OPENMP=1)
    endif()
  endforeach()
endif()

# Python bindings (python/): python/test_<name>.py, run by Debian's pytest with the package of the
# build tree on PYTHONPATH, label "python". Only when the bindings are built (shared library, no
# sanitizer: cmake/python.cmake says why when they are not) and the command they compare with.
if(FFACE_PYTHON_ENABLED AND TARGET fuzzyface-cli)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(script ${python_tests})
    get_filename_component(name ${script} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME python.${name}
             COMMAND ${FFACE_PYTHON_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${script})
    set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 600
                         ENVIRONMENT "${FFACE_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  endforeach()
endif()
