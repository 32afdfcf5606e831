# A separate project that uses the installed harness libraries the way a researcher's own code would.
cmake_minimum_required(VERSION 3.20)
project(skill_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(skill_harness REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE skill::common skill::dmp skill::bt skill::bls skill::sim skill::tasks)
