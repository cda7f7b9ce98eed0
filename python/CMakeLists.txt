# The Python package `clever` (docs/python.md): the extension module `_clever` over the runner and
# the scenario loader, and the pure-Python part (python/clever/*.py), laid out together in
# BUILD/python/clever/ so that `PYTHONPATH=BUILD/python python3 -c 'import clever'` works.
set(_pkg_dir ${PROJECT_BINARY_DIR}/python/clever)
# NO_EXTRAS: no link-time optimisation (its -fno-fat-lto-objects stops clang-tidy) and no stripping.
pybind11_add_module(_clever MODULE NO_EXTRAS src/clever_module.cc)
target_link_libraries(_clever PRIVATE clever::runner clever::scenario)
clever_set_warnings(_clever)
set_target_properties(_clever PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg_dir})
file(GLOB _py_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/clever/*.py")
foreach(_py IN LISTS _py_srcs)
  get_filename_component(_name "${_py}" NAME)
  configure_file("${_py}" "${_pkg_dir}/${_name}" COPYONLY)
endforeach()
