# The viewer and the exchange files, checked outside rif: rif's outputs for every shipped
# experiment and for a design set no config ships (a part placed twice in one design) are made
# first (fixture rif_viewer_outputs, in build/test_outputs/), then
#   viewer.browser   the page in headless Chromium (tools/viewer/test/browser_test.mjs),
#   viewer.gltf      every .glb through the Khronos glTF validator and a reader of its own,
#   viewer.3mf       fabrication/parts.3mf through a reader that knows only the 3MF spec;
# and viewer.timeline, the page's motion on its own.
# tools/setup.sh installs Chromium, Node.js and tools/viewer's npm packages.
add_executable(rif_write_bench_out write_bench_out.cpp)
target_link_libraries(rif_write_bench_out PRIVATE rif_test_support)

set(outputs ${CMAKE_BINARY_DIR}/test_outputs)
set(experiments step_ladder_chair bookshelves bed_cot_desk ladder_stool_hand_truck bookshelf_table_chairs
    office_boxes shoe_rack_laundry_box)
set(out_dirs "")
foreach(e IN LISTS experiments)
  add_test(NAME viewer.outputs.${e}
           COMMAND rif run ${PROJECT_SOURCE_DIR}/configs/${e}.yaml -o ${outputs}/${e} --quiet --threads 1)
  set_tests_properties(viewer.outputs.${e} PROPERTIES FIXTURES_SETUP rif_viewer_outputs)
  list(APPEND out_dirs ${outputs}/${e})
endforeach()
add_test(NAME viewer.outputs.bench_and_table COMMAND rif_write_bench_out ${outputs}/bench_and_table)
set_tests_properties(viewer.outputs.bench_and_table PROPERTIES FIXTURES_SETUP rif_viewer_outputs)
list(APPEND out_dirs ${outputs}/bench_and_table)

find_program(RIF_NODE node REQUIRED)
find_program(RIF_PYTHON python3 REQUIRED)
find_program(RIF_CHROMIUM chromium PATHS /usr/bin)
if(NOT RIF_CHROMIUM)
  set(RIF_CHROMIUM /usr/bin/chromium)  # the test says it is missing
endif()
set(viewer_tests ${PROJECT_SOURCE_DIR}/tools/viewer/test)
add_test(NAME viewer.browser
         COMMAND ${RIF_NODE} ${viewer_tests}/browser_test.mjs --chromium ${RIF_CHROMIUM}
                 --screenshots ${outputs}/screenshots --rif $<TARGET_FILE:rif> ${out_dirs})
add_test(NAME viewer.gltf COMMAND ${RIF_NODE} ${viewer_tests}/check_gltf.mjs ${out_dirs})
add_test(NAME viewer.3mf COMMAND ${RIF_PYTHON} ${PROJECT_SOURCE_DIR}/tools/reference/check_3mf.py ${out_dirs})
set_tests_properties(viewer.browser viewer.gltf viewer.3mf PROPERTIES FIXTURES_REQUIRED rif_viewer_outputs)
# The viewer's motion without a browser (node's test runner).
add_test(NAME viewer.timeline COMMAND ${RIF_NODE} --test ${viewer_tests}/timeline.test.mjs)
set_tests_properties(viewer.browser PROPERTIES TIMEOUT 600)
