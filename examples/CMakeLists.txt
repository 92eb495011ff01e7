# A program built against an installed tailsim (find_package(tailsim)), as a user's own
# tool would be:
#   cmake --install build/release --prefix P
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=P && cmake --build build/examples
# CI builds and runs it (.ci/run).
cmake_minimum_required(VERSION 3.25)
project(tailsim_examples LANGUAGES C CXX)  # C: tailsim's HDF5 dependency needs it

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tailsim 0.1 REQUIRED)

add_executable(replay_published replay_published.cpp)
target_link_libraries(replay_published PRIVATE tailsim::workflows)
