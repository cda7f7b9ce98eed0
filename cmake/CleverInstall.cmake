# `cmake --install` and the exported CMake package `clever` (find_package(clever) -> clever::<layer>).
#
# Layout under the prefix, fixed because clever::DataRoot() (include/clever/core/data_root.h) finds the data
# from the executable: bin/clever, share/clever/{models,scenarios,sweeps,tools/plot*}, include/clever/<layer>/,
# the layer libraries and lib/cmake/clever/ in CMAKE_INSTALL_LIBDIR.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CLEVER_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/clever")

# Called by clever_add_layer: installs and exports clever_<layer> as clever::<layer>, with its headers.
function(clever_install_layer layer)
  set_target_properties(clever_${layer} PROPERTIES EXPORT_NAME ${layer})
  install(TARGETS clever_${layer} EXPORT cleverTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/include/clever/${layer}")
    install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/clever/${layer}" DESTINATION include/clever)
  endif()
endfunction()

# A library found through pkg-config, as the imported target PkgConfig::<prefix>, recorded so that
# cleverConfig.cmake finds it again for the consumers of the layers that link it (OSMesa for render, libsndfile
# for audio). Use it instead of pkg_check_modules for a layer's dependency.
macro(clever_find_pkg prefix module)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(${prefix} REQUIRED IMPORTED_TARGET ${module})
  set_property(GLOBAL APPEND PROPERTY CLEVER_PKG_DEPENDENCIES "${prefix} ${module}")
endmacro()

# After every layer: the export set, cleverConfig.cmake and its version file, the shipped data, and the same
# data layout in the build tree (BUILD/share/clever/* linking to the source tree) so that the build tree's
# binaries find it exactly as the installed one does.
function(clever_install_package)
  install(EXPORT cleverTargets NAMESPACE clever:: DESTINATION ${CLEVER_CMAKE_DIR} FILE cleverTargets.cmake)
  get_property(_pkgs GLOBAL PROPERTY CLEVER_PKG_DEPENDENCIES)
  set(CLEVER_PKG_DEPENDENCIES "")
  foreach(_pkg IN LISTS _pkgs)
    string(APPEND CLEVER_PKG_DEPENDENCIES "clever_find_pkg_dependency(${_pkg})\n")
  endforeach()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cleverConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/cleverConfig.cmake INSTALL_DESTINATION ${CLEVER_CMAKE_DIR})
  # 0.x: a new minor version may break the API.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cleverConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/cleverConfig.cmake ${PROJECT_BINARY_DIR}/cleverConfigVersion.cmake
          DESTINATION ${CLEVER_CMAKE_DIR})
  install(FILES ${PROJECT_BINARY_DIR}/generated/clever/build_info.h DESTINATION include/clever)

  set(_data models scenarios sweeps)
  list(TRANSFORM _data PREPEND "${PROJECT_SOURCE_DIR}/" OUTPUT_VARIABLE _data_dirs)
  install(DIRECTORY ${_data_dirs} DESTINATION share/clever)
  file(GLOB _plots "${PROJECT_SOURCE_DIR}/tools/plot" "${PROJECT_SOURCE_DIR}/tools/plot-*")
  install(PROGRAMS ${_plots} DESTINATION share/clever/tools)

  file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/share/clever")
  foreach(_dir IN LISTS _data ITEMS tools)
    if(NOT IS_SYMLINK "${PROJECT_BINARY_DIR}/share/clever/${_dir}")
      file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${_dir}" "${PROJECT_BINARY_DIR}/share/clever/${_dir}" SYMBOLIC)
    endif()
  endforeach()
endfunction()
