# The `fuzzyface` command: main.c dispatches (commands.def) to one thin file per subcommand in cmd/;
# common/ holds what several subcommands share. Two programs come out of these sources: `fuzzyface`
# with the core's commands, linked against the core's libraries only (their static archives when
# installed, FFACE_TOOL_STATIC_DEPS below: its start-up loads 5 shared libraries), and fuzzyface-media with every command, linked against the media libraries
# too (espeak-ng, libsndfile, cairo and theirs: 57), which `fuzzyface` runs for the commands marked
# FFACE_COMMAND_MEDIA (common/media.h).
set(FFACE_TOOL_CORE_SOURCES
    common/analysis_json.c common/cli.c common/number.c common/complex_cli.c common/complex_json.c common/gnuplot.c
    common/media.c common/plot_input.c common/profile_cli.c common/temps.c
    cmd/complex.c cmd/fap.c cmd/library.c cmd/owa.c cmd/plot.c cmd/rules.c cmd/sets.c cmd/similarity.c cmd/fit.c
    cmd/analyze.c cmd/analyze_out.c)
set(FFACE_TOOL_MEDIA_SOURCES common/render_cli.c
    cmd/animate.c cmd/animate_input.c cmd/animate_timeline.c cmd/render.c cmd/render_html.c cmd/stimuli.c cmd/study.c
    cmd/study_files.c cmd/study_results.c)
find_package(Threads REQUIRED)
file(RELATIVE_PATH FFACE_MEDIA_RELPATH "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_LIBEXECDIR}/fuzzyface/fuzzyface-media")

add_library(fuzzyface-tool-objects OBJECT ${FFACE_TOOL_CORE_SOURCES})
target_include_directories(fuzzyface-tool-objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fuzzyface-tool-objects PRIVATE fuzzyface PkgConfig::JANSSON fface_flags)
target_compile_definitions(fuzzyface-tool-objects PRIVATE FFACE_MEDIA_RELPATH="${FFACE_MEDIA_RELPATH}")

add_executable(fuzzyface-media main.c ${FFACE_TOOL_MEDIA_SOURCES} $<TARGET_OBJECTS:fuzzyface-tool-objects>)
target_link_libraries(fuzzyface-media PRIVATE fuzzyface fuzzyface-anim fuzzyface-render PkgConfig::JANSSON
                      Threads::Threads fface_flags)
add_executable(fuzzyface-cli main.c $<TARGET_OBJECTS:fuzzyface-tool-objects>)
set_target_properties(fuzzyface-cli PROPERTIES OUTPUT_NAME fuzzyface)
target_compile_definitions(fuzzyface-cli PRIVATE FFACE_TOOL_CORE=1)

# FFACE_TOOL_STATIC_DEPS: `fuzzyface` links the static archives of GSL, jansson and libxml2 (and of
# the libraries libxml2's pkg-config --static names, ICU excepted) instead of their shared
# libraries. Each shared library costs its loading, relocation and initialisation at every start
# (15 of them: `fuzzyface --version` took 4.5 ms of CPU, 2.4 ms with the archives); the archives
# bring only the objects the command uses. ICU (libxml2's converters for encodings iconv does not
# know: libicuuc, libicudata, libstdc++, libgcc_s) is opened when first needed (common/icu_lazy.c).
# Without every archive (or ICU's headers, when libxml2 needs ICU) the shared libraries are linked.
set(FFACE_TOOL_STATIC_LIBS "")
if(FFACE_TOOL_STATIC_DEPS)
  pkg_check_modules(FFACE_XML2_PC QUIET libxml-2.0)
  set(fface_static_names gsl gslcblas jansson)
  set(fface_icu_lazy FALSE)
  foreach(n ${FFACE_XML2_PC_STATIC_LIBRARIES})
    if(n MATCHES "^icu")
      set(fface_icu_lazy TRUE)
    elseif(NOT n MATCHES "^(m|dl|pthread)$")
      list(APPEND fface_static_names ${n})
    endif()
  endforeach()
  if(NOT FFACE_XML2_PC_FOUND)
    list(APPEND fface_static_names xml2)
  endif()
  set(fface_static_ok TRUE)
  foreach(n ${fface_static_names})
    find_library(FFACE_STATIC_${n} NAMES lib${n}.a)
    if(FFACE_STATIC_${n})
      list(APPEND FFACE_TOOL_STATIC_LIBS ${FFACE_STATIC_${n}})
    else()
      set(fface_static_ok FALSE)
      message(STATUS "fuzzyface: no lib${n}.a, the command links the shared libraries")
    endif()
  endforeach()
  if(fface_icu_lazy)
    find_path(FFACE_ICU_INCLUDE_DIR unicode/ucnv.h)
    if(NOT FFACE_ICU_INCLUDE_DIR)
      set(fface_static_ok FALSE)
      message(STATUS "fuzzyface: libxml2 needs ICU and its headers are missing, the command links the shared libraries")
    endif()
  endif()
  if(NOT fface_static_ok)
    set(FFACE_TOOL_STATIC_LIBS "")
  endif()
endif()
if(FFACE_TOOL_STATIC_LIBS)
  # the core's archive by its file: the target would bring its shared GSL and libxml2 along
  add_dependencies(fuzzyface-cli fuzzyface)
  set_target_properties(fuzzyface-cli PROPERTIES LINK_DEPENDS "$<TARGET_FILE:fuzzyface>")
  target_include_directories(fuzzyface-cli PRIVATE $<TARGET_PROPERTY:fuzzyface,INTERFACE_INCLUDE_DIRECTORIES>
                             ${GSL_INCLUDE_DIRS})
  target_link_libraries(fuzzyface-cli PRIVATE $<TARGET_FILE:fuzzyface> ${FFACE_TOOL_STATIC_LIBS} m
                        ${CMAKE_DL_LIBS} Threads::Threads fface_flags)
  if(fface_icu_lazy)
    target_sources(fuzzyface-cli PRIVATE common/icu_lazy.c)
    target_include_directories(fuzzyface-cli PRIVATE ${FFACE_ICU_INCLUDE_DIR})
  endif()
  message(STATUS "fuzzyface: static archives ${FFACE_TOOL_STATIC_LIBS} (ICU when first used: ${fface_icu_lazy})")
else()
  target_link_libraries(fuzzyface-cli PRIVATE fuzzyface PkgConfig::JANSSON Threads::Threads fface_flags)
endif()
set(FFACE_TOOL_ICU_LAZY ${fface_icu_lazy} PARENT_SCOPE)
add_dependencies(fuzzyface-cli fuzzyface-media)   # whoever builds the command gets both programs
foreach(t fuzzyface-cli fuzzyface-media)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(FFACE_OPENMP AND OpenMP_C_FOUND)
    target_link_libraries(${t} PRIVATE OpenMP::OpenMP_C)
  endif()
endforeach()
if(FFACE_OPENMP AND OpenMP_C_FOUND)
  target_link_libraries(fuzzyface-tool-objects PRIVATE OpenMP::OpenMP_C)
  target_compile_definitions(fuzzyface-tool-objects PUBLIC FFACE_HAVE_OPENMP=1)
  target_compile_definitions(fuzzyface-media PRIVATE FFACE_HAVE_OPENMP=1)
  target_compile_definitions(fuzzyface-cli PRIVATE FFACE_HAVE_OPENMP=1)
endif()
install(TARGETS fuzzyface-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fuzzyface-media RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/fuzzyface)

# Man pages fuzzyface(1) and fuzzyface-COMMAND(1), written by the built command from its own --help
# texts (scripts/manpages.sh), so that the pages say what --help says.
set(FFACE_MAN_DIR ${CMAKE_CURRENT_BINARY_DIR}/man)
add_custom_command(OUTPUT ${FFACE_MAN_DIR}/fuzzyface.1
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/manpages.sh $<TARGET_FILE:fuzzyface-cli> ${FFACE_MAN_DIR}
  DEPENDS fuzzyface-cli ${PROJECT_SOURCE_DIR}/scripts/manpages.sh
  COMMENT "Man pages from --help")
add_custom_target(fuzzyface-man ALL DEPENDS ${FFACE_MAN_DIR}/fuzzyface.1)
install(DIRECTORY ${FFACE_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 FILES_MATCHING PATTERN "*.1")
