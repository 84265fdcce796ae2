find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per source folder: tests/<folder>/*.cpp -> test_<folder>.
foreach(folder ice bullet_ext hydro mooring scenes)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(_tests)
    add_executable(test_${folder} ${_tests})
    target_link_libraries(test_${folder} PRIVATE icebond_scenes GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${folder} PRIVATE
      ICEBOND_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      ICEBOND_CLI_PATH="$<TARGET_FILE:icebond>")
    add_dependencies(test_${folder} icebond)
    gtest_discover_tests(test_${folder} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
