# Warnings as errors on the project's own targets only (not on third-party headers).
function(clever_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual -Werror)
  if(CLEVER_SANITIZE)
    # GCC 12's flow warnings misfire under -fsanitize (e.g. -Wmaybe-uninitialized on a std::variant of
    # vectors in a test): the sanitizer build reports warnings without failing; the release build (CI's
    # first build) keeps -Werror.
    target_compile_options(${target} PRIVATE -Wno-error)
  endif()
endfunction()

# One library per layer: every .cc under src/<layer>/ goes into clever_<layer>.
function(clever_add_layer layer)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cc")
  if(NOT _srcs)  # a layer that is headers only so far
    add_library(clever_${layer} INTERFACE)
    target_include_directories(clever_${layer} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(clever_${layer} INTERFACE ${ARG_DEPS})
    add_library(clever::${layer} ALIAS clever_${layer})
    clever_install_layer(${layer})
    return()
  endif()
  add_library(clever_${layer} STATIC ${_srcs})
  add_library(clever::${layer} ALIAS clever_${layer})
  target_include_directories(clever_${layer} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(clever_${layer} PUBLIC ${ARG_DEPS})
  set_target_properties(clever_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  clever_set_warnings(clever_${layer})
  clever_install_layer(${layer})  # cmake/CleverInstall.cmake
endfunction()
