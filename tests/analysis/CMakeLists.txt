# The analysis tools (docs/analysis.md): the solvo_analysis package (python/) on a hand-made
# run with known answers and on bad input, its installation with pip, and the ParaView plugin
# (paraview/solvo_filters.py) in pvpython against the package on a real run.
set(out ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME analysis.package_measures
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_package.py ${out}/package)
# pip install ./python, offline (Debian's setuptools, no build isolation), in a venv that sees
# Debian's h5py and numpy; from a copy, as pip builds in the source folder.
add_test(NAME analysis.pip_install COMMAND sh -c
  "set -e; rm -rf \"$2\"; mkdir -p \"$2\"; cp -r \"$1\" \"$2/src\"; /usr/bin/python3 -m venv --system-site-packages \"$2/venv\"; \"$2/venv/bin/pip\" install -q --no-build-isolation --no-deps --no-index \"$2/src\"; cd /; \"$2/venv/bin/python\" -c \"import solvo_analysis, sys; p = solvo_analysis.__file__; print(p); sys.exit(0 if p.startswith('$2/venv/') else 1)\""
  sh ${CMAKE_SOURCE_DIR}/python ${out}/pip)
add_test(NAME analysis.paraview_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_plugin_check.sh $<TARGET_FILE:solvo> ${CMAKE_BINARY_DIR}
  ${out}/plugin)
set_tests_properties(analysis.paraview_plugin PROPERTIES
  ENVIRONMENT SOLVO_CACHE_DIR=${out}/cache)
set_tests_properties(analysis.package_measures analysis.pip_install analysis.paraview_plugin
  PROPERTIES LABELS "analysis")
