# The peer benchmark's harness (bench/peers, docs/peers.md) on a tiny phantom; the benchmark itself is
# slow and not run here. Each test exits 77 (skipped, with the reason) where numpy, or VTK's Python
# bindings and Xvfb, are not installed (bench/peers/install-peers.sh).
if(TARGET peer_shapetf AND TARGET shapetf)
  foreach(part IN ITEMS shapetf driver vtk)
    if(part STREQUAL "shapetf")
      set(name "bench: peers harness smoke")
    else()
      set(name "bench: peers harness smoke, ${part} side")
    endif()
    add_test(NAME "${name}"
             COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/test_peers_smoke.py" ${part}
                     "$<TARGET_FILE:peer_shapetf>" "$<TARGET_FILE:shapetf>" "${CMAKE_BINARY_DIR}/test-tmp/peers-${part}")
    set_tests_properties("${name}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()
