# A program outside the project that uses an installed fuzzyface (tests/cli/install.sh).
cmake_minimum_required(VERSION 3.18)
project(fuzzyface_consumer C)
find_package(fuzzyface REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE fuzzyface::fuzzyface)
