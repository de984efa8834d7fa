# rif-make-designs: the paper's furniture designs (board specs in configs/designs/specs/) as
# watertight OBJ meshes (configs/designs/*.obj). Independent of rif_framework on purpose.
# CGAL lives in mesh.cpp only (it compiles slowly).
add_executable(rif-make-designs make_designs.cpp spec.cpp mesh.cpp)
target_link_libraries(rif-make-designs PRIVATE CGAL::CGAL yaml-cpp)

# rif_designs_tests (tests/designs/) runs this tool; the test target is defined later, in tests/,
# so add the dependency once the whole project has been read.
function(_rif_designs_test_dependency)
  if(TARGET rif_designs_tests)
    add_dependencies(rif_designs_tests rif-make-designs)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _rif_designs_test_dependency)
