# A program of your own on the installed evodyn: configure with
#   cmake -S examples/custom_task -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.20)
project(custom_task LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(evodyn REQUIRED)
add_executable(custom_task main.cpp)
# The GA, the thread pool and the CTRNN: no MuJoCo needed for a task without a body.
target_link_libraries(custom_task PRIVATE evodyn::ga evodyn::eval evodyn::ctrnn)
