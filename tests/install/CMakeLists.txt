# A downstream project using the installed CMake package.
cmake_minimum_required(VERSION 3.18)
project(rotorsfd_consumer C)
find_package(rotorsfd 0.1 CONFIG REQUIRED)
add_executable(consumer_shared consumer.c)
target_link_libraries(consumer_shared PRIVATE rotorsfd::rotorsfd rotorsfd::sfdopt)
add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE rotorsfd::rotorsfd_static rotorsfd::sfdopt_static)
# libsfdopt alone: its targets bring neither GSL nor jansson (run.sh checks
# the link lines)
add_executable(consumer_sfdopt_shared consumer_sfdopt.c)
target_link_libraries(consumer_sfdopt_shared PRIVATE rotorsfd::sfdopt)
add_executable(consumer_sfdopt_static consumer_sfdopt.c)
target_link_libraries(consumer_sfdopt_static PRIVATE rotorsfd::sfdopt_static)
