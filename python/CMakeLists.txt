# The Python module (docs/python.md), built into build/python/tessera so that the build tree
# imports it with PYTHONPATH=build/python; its pytest suite runs under ctest.
# NO_EXTRAS: no link-time optimisation (the module is a thin binding; its link ran serially).
pybind11_add_module(_tessera NO_EXTRAS tessera_module.cpp)
target_link_libraries(_tessera PRIVATE tessera)
# Meshes from NumPy get smooth normals as scene files' meshes do (src/scene/mesh_build.h).
target_include_directories(_tessera PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(_tessera PRIVATE ${TESSERA_WARNINGS})
set(TESSERA_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set_target_properties(_tessera PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TESSERA_PYTHON_DIR}/tessera)
foreach(f __init__.py __init__.pyi py.typed dask.py dask.pyi)
  configure_file(tessera/${f} ${TESSERA_PYTHON_DIR}/tessera/${f} COPYONLY)
endforeach()

if(TESSERA_BUILD_TESTS)
  add_test(NAME Python.pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${TESSERA_PYTHON_DIR};TESSERA_CLI=$<TARGET_FILE:tessera_cli>;TESSERA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # pip install . with no index, from a copy of the tree, the module taken from this build.
  add_test(NAME Python.PipInstallNeedsNoIndex
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install_test.sh ${Python_EXECUTABLE}
      ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip_install)
  set_tests_properties(Python.PipInstallNeedsNoIndex PROPERTIES TIMEOUT 300)
endif()
