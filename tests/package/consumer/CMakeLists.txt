# A downstream project that uses an installed tide through find_package.
cmake_minimum_required(VERSION 3.25)
project(tide_consumer LANGUAGES CXX)
find_package(tide 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tide::ipopt)
