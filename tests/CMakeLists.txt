find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per source folder: tests/<folder>/*.cpp -> test_<folder>, linked only with
# that folder's library (so an unfinished file elsewhere does not stop a folder's tests).
set(_lib_common icebond_options)
set(_lib_ice icebond_ice)
set(_lib_hydro icebond_hydro)
set(_lib_mooring icebond_mooring icebond_hydro)
set(_lib_bullet_ext icebond_btx)
set(_lib_floater icebond_floater)
set(_lib_calibration icebond_calibration)
set(_lib_scenes icebond_scenes)
foreach(folder common ice hydro mooring bullet_ext floater calibration scenes)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(_tests)
    add_executable(test_${folder} ${_tests})
    target_link_libraries(test_${folder} PRIVATE ${_lib_${folder}} GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${folder} PRIVATE ICEBOND_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    if(folder STREQUAL "scenes" OR folder STREQUAL "calibration")  # their tests also run the CLI
      target_compile_definitions(test_${folder} PRIVATE ICEBOND_CLI_PATH="$<TARGET_FILE:icebond>")
      add_dependencies(test_${folder} icebond)
    endif()
    # ctest runs two programs at a time on the two cores: waiting OpenMP threads sleep instead of spinning
    # (oversubscribed spinning made the suite several times slower), and the radiation solver's many small
    # parallel regions run on one thread (OC3 checks: 28 s each two at a time with two threads, 2.7 s with one)
    # (a second property, not a ';' list: a list does not survive gtest_discover_tests' PROPERTIES)
    set(_one_thread)
    if(folder STREQUAL "hydro")
      set(_one_thread ENVIRONMENT_MODIFICATION "OMP_NUM_THREADS=set:1")
    endif()
    gtest_discover_tests(test_${folder} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 ENVIRONMENT "OMP_WAIT_POLICY=passive"
                         ${_one_thread})
  endif()
endforeach()

# The paper workflow end to end on its tiny configuration (every rule, every figure, results.csv).
add_test(NAME paper_workflow_tiny COMMAND ${PROJECT_SOURCE_DIR}/workflows/paper/test_tiny.sh $<TARGET_FILE:icebond>)
set_tests_properties(paper_workflow_tiny PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1800 LABELS workflow)
# The dt-ensemble workflow on its tiny configuration (runs at two dt-fractions, the comparison table).
add_test(NAME dt_ensemble_workflow_tiny COMMAND ${PROJECT_SOURCE_DIR}/workflows/dt_ensemble/test_tiny.sh $<TARGET_FILE:icebond>)
set_tests_properties(dt_ensemble_workflow_tiny PROPERTIES TIMEOUT 600 LABELS workflow)

# The installed package: cmake --install into a temporary prefix, then examples/ built and run out of tree.
add_test(NAME examples_installed COMMAND ${PROJECT_SOURCE_DIR}/examples/test_installed.sh ${PROJECT_BINARY_DIR})
set_tests_properties(examples_installed PROPERTIES TIMEOUT 1200 LABELS examples)

# The multiblock snapshots of a tiny spar-ice run parse, agree with the bond graph and the hull's
# analytic area and volume, and render to three PNGs and an MP4 (tools/test_snapshots.py).
add_test(NAME snapshots_and_pictures COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/test_snapshots.py $<TARGET_FILE:icebond>)
set_tests_properties(snapshots_and_pictures PROPERTIES TIMEOUT 600 LABELS pictures)

# The parser fuzz targets under AddressSanitizer and UndefinedBehaviorSanitizer in every test run: the
# parsers' own sources (hydro, mooring, the floater/INI/parameter readers) are compiled here with the
# sanitizers and linked before the regular libraries, which supply the rest uninstrumented (the linker
# takes no library member whose symbols these objects already define).
option(ICEBOND_FUZZ_SANITIZED "Build and run the parser fuzz targets under ASan and UBSan" ON)
if(ICEBOND_FUZZ_SANITIZED AND NOT ICEBOND_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_fuzz_parsers hydro/wamit_reader.cpp hydro/triangle_mesh.cpp mooring/moordyn_reader.cpp floater/floater.cpp
      runtime/ini_file.cpp runtime/parameters.cpp)
  list(TRANSFORM _fuzz_parsers PREPEND ${PROJECT_SOURCE_DIR}/)
  add_executable(test_fuzz_sanitized ${CMAKE_CURRENT_SOURCE_DIR}/scenes/test_fuzz_parsers.cpp ${_fuzz_parsers})
  target_compile_options(test_fuzz_sanitized PRIVATE -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=all)
  target_link_options(test_fuzz_sanitized PRIVATE -fsanitize=address,undefined)
  target_compile_definitions(test_fuzz_sanitized PRIVATE ICEBOND_FLOATER_DIR="${PROJECT_SOURCE_DIR}/floaters"
                             ICEBOND_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(test_fuzz_sanitized PRIVATE icebond_btx icebond_mooring icebond_hydro Boost::program_options
                        GTest::gtest GTest::gtest_main)
  add_test(NAME fuzz_parsers_sanitized COMMAND test_fuzz_sanitized)
  set_tests_properties(fuzz_parsers_sanitized PROPERTIES TIMEOUT 900 LABELS fuzz
                       ENVIRONMENT "ICEBOND_FUZZ_ITERATIONS=1000;ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# The Python module (python/, docs/python.md): pytest over the build tree's package, one ctest per
# file so that ctest -j runs them side by side; the CLI they compare with comes in ICEBOND_CLI.
if(ICEBOND_BUILD_PYTHON)
  # the C++ example that examples/python/pile_in_ice.py mirrors, built in-tree to compare their CSVs
  add_executable(pile_in_ice_example ${PROJECT_SOURCE_DIR}/examples/pile_in_ice/main.cpp)
  target_link_libraries(pile_in_ice_example PRIVATE icebond_btx)
  file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(_test ${_python_tests})
    get_filename_component(_name ${_test} NAME_WE)
    add_test(NAME python_${_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_${_name} PROPERTIES TIMEOUT 300 LABELS python ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ICEBOND_CLI=$<TARGET_FILE:icebond>;ICEBOND_PILE_EXAMPLE=$<TARGET_FILE:pile_in_ice_example>;OMP_WAIT_POLICY=passive;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
