# The Python module: the extension icebond._icebond (the scenes, the run loop and the world, linked
# in whole as in the CLI) and the pure-Python package icebond/ around it. Both land in
# ${PROJECT_BINARY_DIR}/python/icebond, so PYTHONPATH=<build>/python imports it from the build tree.
pybind11_add_module(_icebond MODULE icebond_module.cpp world_module.cpp)
target_link_libraries(_icebond PRIVATE icebond_scenes)
set(ICEBOND_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/icebond)
set_target_properties(_icebond PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ICEBOND_PYTHON_PACKAGE_DIR})

file(GLOB ICEBOND_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/icebond/*.py)
set(_copied)
foreach(_py ${ICEBOND_PYTHON_SOURCES})
  get_filename_component(_name ${_py} NAME)
  add_custom_command(OUTPUT ${ICEBOND_PYTHON_PACKAGE_DIR}/${_name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_py} ${ICEBOND_PYTHON_PACKAGE_DIR}/${_name}
                     DEPENDS ${_py} COMMENT "python/icebond/${_name}")
  list(APPEND _copied ${ICEBOND_PYTHON_PACKAGE_DIR}/${_name})
endforeach()
add_custom_target(icebond_python_package ALL DEPENDS ${_copied})
add_dependencies(_icebond icebond_python_package)

# cmake --install: <prefix>/lib/python3.X/site-packages/icebond (docs/python.md says which PYTHONPATH)
set(ICEBOND_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "where cmake --install puts the Python package icebond (relative to the prefix)")
install(TARGETS _icebond LIBRARY DESTINATION ${ICEBOND_PYTHON_INSTALL_DIR}/icebond)
install(FILES ${ICEBOND_PYTHON_SOURCES} DESTINATION ${ICEBOND_PYTHON_INSTALL_DIR}/icebond)
