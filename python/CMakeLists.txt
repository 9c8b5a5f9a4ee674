# The Python module `grasp`: the package python/grasp/ (pure Python: numpy arrays, warnings,
# result classes) around the extension grasp._grasp (pybind11), a thin layer over grasp::io.
pybind11_add_module(grasp_python MODULE grasp_module.cc)
target_link_libraries(grasp_python PRIVATE grasp::io grasp::batch grasp::report)
# the commands write the version into their outputs; so does the module
target_compile_definitions(grasp_python PRIVATE GRASP_VERSION="${PROJECT_VERSION}")

# the importable package in the build tree: BUILD/python/grasp/
set(GRASP_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(grasp_python PROPERTIES OUTPUT_NAME _grasp
                      LIBRARY_OUTPUT_DIRECTORY ${GRASP_PYTHON_DIR}/grasp)
set(GRASP_PYTHON_SOURCES __init__.py __init__.pyi py.typed)
foreach(file ${GRASP_PYTHON_SOURCES})
  configure_file(grasp/${file} ${GRASP_PYTHON_DIR}/grasp/${file} COPYONLY)
endforeach()

# installed as PREFIX/lib/python3/dist-packages/grasp (PYTHONPATH=PREFIX/lib/python3/dist-packages)
set(GRASP_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python package grasp is installed, relative to the prefix")
install(TARGETS grasp_python LIBRARY DESTINATION ${GRASP_PYTHON_INSTALL_DIR}/grasp)
foreach(file ${GRASP_PYTHON_SOURCES})
  install(FILES grasp/${file} DESTINATION ${GRASP_PYTHON_INSTALL_DIR}/grasp)
endforeach()

# the pytest suite, one ctest test per file, against the build's module and `grasp` command;
# a file with skipped tests and no failure exits with 77 (tests/conftest.py) and shows as skipped,
# `-rs` prints why. Missing numpy or pytest stops the configuration (the tests must not vanish).
if(GRASP_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE GRASP_PYTEST_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(GRASP_PYTEST_MISSING)
    message(FATAL_ERROR "grasp: ${Python_EXECUTABLE} lacks numpy or pytest, which the Python "
            "tests need: bash scripts/install_deps.sh, or -DGRASP_BUILD_TESTS=OFF or "
            "-DGRASP_BUILD_PYTHON=OFF")
  else()
    foreach(suite mesh evaluate evaluate_poses plan scene report errors threads database build_database
                  version hostile fuzz_types)
      add_test(NAME python_${suite}
               COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
                       ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${suite}.py)
      set_tests_properties(python_${suite} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT
        "PYTHONPATH=${GRASP_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;GRASP_CLI=$<TARGET_FILE:grasp>;GRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRASP_SHARED_DIR=${GRASP_SHARED_DIR};GRASP_PYTEST_SKIP_CODE=77")
    endforeach()
    # test_threads.py's Ctrl-C test relies on it: an uninterrupted plan would outlast it
    set_tests_properties(python_threads PROPERTIES TIMEOUT 120)
    # the examples run (the YCB one skips without ../shared; it writes its PNG into the build)
    add_test(NAME python_example_box
             COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/evaluate_box.py)
    add_test(NAME python_example_ycb_sections
             COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/plan_ycb_sections.py
                     ${CMAKE_CURRENT_BINARY_DIR}/ycb_sections.png)
    set_tests_properties(python_example_box python_example_ycb_sections PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${GRASP_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
    set_tests_properties(python_example_box PROPERTIES
                         PASS_REGULAR_EXPRESSION "status ok, force closure True, 416 hyperplanes")
    set_tests_properties(python_example_ycb_sections PROPERTIES
                         PASS_REGULAR_EXPRESSION "wrote .*ycb_sections.png" SKIP_REGULAR_EXPRESSION "skipped:")
    # the installed module imports from a clean PYTHONPATH (tests/CMakeLists.txt installs it)
    set(prefix ${CMAKE_BINARY_DIR}/install_test/prefix)
    add_test(NAME python_installed
             COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONHOME
                     PYTHONPATH=${prefix}/${GRASP_PYTHON_INSTALL_DIR} ${Python_EXECUTABLE} -c
                     "import grasp, sys; assert grasp.__file__.startswith(sys.argv[1]), grasp.__file__; r = grasp.evaluate(grasp.Mesh.load(sys.argv[2]), [[1,0,0],[-1,0,0],[0,1,0],[0,-1,0]], [[-1,0,0],[1,0,0],[0,-1,0],[0,1,0]]); print('installed grasp', grasp.__version__, r.num_hyperplanes)"
                     ${prefix} ${PROJECT_SOURCE_DIR}/data/box_2x2x5.obj)
    # run outside the build's python/ folder, which `python -c` would put first on sys.path
    set_tests_properties(python_installed PROPERTIES FIXTURES_REQUIRED grasp_installed
                         WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/install_test
                         PASS_REGULAR_EXPRESSION "installed grasp .* 416")
    # `pip install .` into a venv, then the whole pytest suite against it (tests/pip_install.cmake)
    add_test(NAME python_pip
             COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DWORK_DIR=${CMAKE_BINARY_DIR}/pip_test -DCLI=$<TARGET_FILE:grasp>
                     -DSHARED_DIR=${GRASP_SHARED_DIR} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                     -P ${PROJECT_SOURCE_DIR}/tests/pip_install.cmake)
    set_tests_properties(python_pip PROPERTIES LABELS pip TIMEOUT 3000)
  endif()
endif()
