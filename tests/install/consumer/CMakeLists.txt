# A tiny application outside the project that uses an installed libthermalDEM.
cmake_minimum_required(VERSION 3.18)
project(thermalDEMConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(thermalDEM REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE thermalDEM::thermalDEM)
