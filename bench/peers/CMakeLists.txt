# Our side of the peer comparisons in bench/peers/*/ (the scripts there run these programs).
add_executable(peer_periodic_channel periodic_channel.cpp)
target_link_libraries(peer_periodic_channel PRIVATE proppant::proppant proppant_warnings)
target_include_directories(peer_periodic_channel PRIVATE ${PROJECT_SOURCE_DIR}/examples/common)
