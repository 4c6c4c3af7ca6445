# The Python module `clothsim` (docs/python.md): build/python/clothsim.*.so,
# importable with PYTHONPATH=build/python, installed beside the system's modules.
pybind11_add_module(clothsim_python clothsim_module.cpp)
target_link_libraries(clothsim_python PRIVATE clothsim_core clothsim_options)
set_target_properties(clothsim_python PROPERTIES OUTPUT_NAME clothsim
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# A path under the install prefix that Debian's python3 searches (for /usr/local: /usr/local/lib/python3.11/dist-packages).
set(CLOTHSIM_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where cmake --install puts the Python module (relative: under the prefix)")
install(TARGETS clothsim_python LIBRARY DESTINATION ${CLOTHSIM_PYTHON_INSTALL_DIR})
