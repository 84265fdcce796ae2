# A moored buoy of one's own in fed level ice, a SteppedScene run by IceBond's installed loop, built
# against the installed IceBond package:
#   cmake -S examples/moored_buoy_in_ice -B build-buoy -DCMAKE_PREFIX_PATH=<IceBond prefix> && cmake --build build-buoy
#   build-buoy/moored_buoy_in_ice run out-buoy     (then: resume out-buoy 4.8 goes on to 4.8 s; help: the keys)
cmake_minimum_required(VERSION 3.20)
project(moored_buoy_in_ice LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(IceBond CONFIG REQUIRED)
add_executable(moored_buoy_in_ice main.cpp)
target_link_libraries(moored_buoy_in_ice PRIVATE IceBond::floater IceBond::runtime)
# the default of the scene's `floater` key: the definition beside this file
target_compile_definitions(moored_buoy_in_ice PRIVATE BUOY_FILE="${CMAKE_CURRENT_SOURCE_DIR}/buoy.ini")
