# The core library: one .c per module under src/, one header per module under include/fuzzyface/.
configure_file(include/fuzzyface/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzyface/version.h @ONLY)

file(GLOB FFACE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
add_library(fuzzyface ${FFACE_CORE_SOURCES})
add_library(fuzzyface::fuzzyface ALIAS fuzzyface)
set_target_properties(fuzzyface PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 C_VISIBILITY_PRESET default)
target_include_directories(fuzzyface
  PUBLIC  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
          $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fuzzyface PUBLIC GSL::gsl m PRIVATE LibXml2::LibXml2 $<BUILD_INTERFACE:fface_flags>)
target_compile_definitions(fuzzyface PRIVATE
  FFACE_DATADIR_BUILD="${FFACE_DATADIR_BUILD}" FFACE_DATADIR_INSTALL="${FFACE_DATADIR_INSTALL}")
set(FFACE_CONFIG_NEEDS_OPENMP FALSE)
set(FFACE_PC_LIBS_PRIVATE "-lm")
if(FFACE_OPENMP AND OpenMP_C_FOUND)
  target_link_libraries(fuzzyface PRIVATE OpenMP::OpenMP_C)
  target_compile_definitions(fuzzyface PRIVATE FFACE_HAVE_OPENMP=1)
  set(FFACE_CONFIG_NEEDS_OPENMP TRUE)
  set(FFACE_PC_LIBS_PRIVATE "-lm ${OpenMP_C_FLAGS}")
endif()

install(TARGETS fuzzyface EXPORT fuzzyfaceTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fuzzyface DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzyface/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fuzzyface)

include(CMakePackageConfigHelpers)
install(EXPORT fuzzyfaceTargets NAMESPACE fuzzyface:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyface)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fuzzyfaceConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fuzzyfaceConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyface)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fuzzyfaceConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fuzzyfaceConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fuzzyfaceConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyface)
# From <libdir>/pkgconfig back up to the prefix, for a relocatable .pc file.
file(RELATIVE_PATH FFACE_PC_UP "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(${PROJECT_SOURCE_DIR}/cmake/fuzzyface.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fuzzyface.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fuzzyface.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Consumers of the core, each its own target (DESIGN.md): they bring the heavy dependencies, the core
# never links them. Static libraries used by the command; not installed (their headers are, under
# fuzzyface/anim/ and fuzzyface/render.h, for reading the command's data structures).
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET GLOBAL espeak-ng)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET GLOBAL sndfile)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)

file(GLOB FFACE_ANIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/anim/*.c)
add_library(fuzzyface-anim STATIC ${FFACE_ANIM_SOURCES})
target_include_directories(fuzzyface-anim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fuzzyface-anim PUBLIC fuzzyface
  PRIVATE LibXml2::LibXml2 PkgConfig::ESPEAK_NG PkgConfig::SNDFILE GSL::gsl m fface_flags)

file(GLOB FFACE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/render/*.c)
if(FFACE_RENDER_SOURCES)
  add_library(fuzzyface-render STATIC ${FFACE_RENDER_SOURCES})
  target_include_directories(fuzzyface-render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(fuzzyface-render PUBLIC fuzzyface PRIVATE LibXml2::LibXml2 PkgConfig::CAIRO m fface_flags)
endif()
