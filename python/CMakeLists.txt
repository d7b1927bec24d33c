# The Python module `evodyn`: bindings on the library's layers (never on the CLI), built into
# build/python/ so that `PYTHONPATH=build/python /usr/bin/python3` imports it.
file(GLOB EVODYN_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(evodyn_python ${EVODYN_PYTHON_SOURCES})
set_target_properties(evodyn_python PROPERTIES OUTPUT_NAME evodyn LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_options(evodyn_python PRIVATE ${EVODYN_WARNINGS})
target_link_libraries(evodyn_python PRIVATE evodyn::evodyn)

# Relative to PREFIX; the default is the user site folder of `cmake --install build --prefix ~/.local`.
set(EVODYN_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
    CACHE STRING "Where `cmake --install` puts the evodyn Python module, relative to the prefix")
install(TARGETS evodyn_python LIBRARY DESTINATION ${EVODYN_PYTHON_INSTALL_DIR})
# The module finds the shipped MJCF and configs from where it lies (data_dir.cpp): in the build
# tree beside build/python, once installed at PREFIX/share/evodyn.
file(RELATIVE_PATH installed_data_dir /prefix/${EVODYN_PYTHON_INSTALL_DIR} /prefix/share/evodyn)
target_compile_definitions(evodyn_python PRIVATE EVODYN_INSTALLED_DATA_DIR="${installed_data_dir}")

if(EVODYN_BUILD_TESTS)
  add_test(NAME python_bindings
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python_bindings PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;EVODYN_BINARY=$<TARGET_FILE:evodyn>;EVODYN_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    TIMEOUT 300)
  # experiments/reproduce.py end to end at smoke scale: the report's claims, which a paper-scale run
  # reaches only after hours.
  add_test(NAME reproduction_smoke
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/reproduction)
  set_tests_properties(reproduction_smoke PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;EVODYN_BINARY=$<TARGET_FILE:evodyn>;EVODYN_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    TIMEOUT 900)
  # examples/notebook.ipynb, executed headless as a user would run it; a failing cell fails the test.
  find_program(EVODYN_JUPYTER jupyter)
  if(EVODYN_JUPYTER)
    add_test(NAME python_notebook
             COMMAND ${EVODYN_JUPYTER} nbconvert --to notebook --execute ${CMAKE_SOURCE_DIR}/examples/notebook.ipynb
                     --output-dir ${CMAKE_BINARY_DIR}/notebook --ExecutePreprocessor.timeout=300)
    set_tests_properties(python_notebook PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;EVODYN_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYDEVD_DISABLE_FILE_VALIDATION=1"
      TIMEOUT 600)
  else()
    message(WARNING "jupyter not found (Debian jupyter-nbconvert, python3-ipykernel): examples/notebook.ipynb is not tested")
  endif()
endif()
