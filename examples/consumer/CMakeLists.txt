# A program of your own against an installed rubsim (docs/user-guide.md, "Installing rubsim"):
#
#   cmake --install build --prefix $HOME/opt/rubsim
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=$HOME/opt/rubsim
#   cmake --build consumer-build && consumer-build/custom_rotor out.h5
#
# It builds examples/custom_rotor.cpp, the in-tree example, against the installed package only.
cmake_minimum_required(VERSION 3.18)
project(rubsim_consumer LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(rubsim 0.1 REQUIRED)

add_executable(custom_rotor ${CMAKE_CURRENT_SOURCE_DIR}/../custom_rotor.cpp)
target_link_libraries(custom_rotor PRIVATE rubsim::rubsim)
