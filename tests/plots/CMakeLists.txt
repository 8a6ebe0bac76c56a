# The matplotlib figures and TUM trajectories of navbox-sim: each program run
# briefly with --plot (and --tum), the PNGs and TUM files checked, each
# script run again on its own on the report, and each script's --help.
set(check ${NAVBOX_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_outputs.py --python ${NAVBOX_PYTHON})
set(scripts ${PROJECT_SOURCE_DIR}/sim/plots)
set(out ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME navbox-sim.plot-flight
         COMMAND ${check} --png ${out}/flight.png --tum ${out}/flight_truth.tum --tum ${out}/flight_estimate.tum
                 --standalone ${scripts}/plot_flight.py ${out}/flight.json ${out}/flight-again.png
                 -- $<TARGET_FILE:navbox-sim> flight --duration 20 --json ${out}/flight.json
                    --plot ${out}/flight.png --tum ${out}/flight)
add_test(NAME navbox-sim.plot-lr24h
         COMMAND ${check} --png ${out}/lr24h.png --tum ${out}/lr24h_truth.tum --tum ${out}/lr24h_estimate.tum
                 --standalone ${scripts}/plot_landmark.py ${out}/lr24h.json ${out}/lr24h-again.png
                 -- $<TARGET_FILE:navbox-sim> lr24h --hours 0.02 --json ${out}/lr24h.json
                    --plot ${out}/lr24h.png --tum ${out}/lr24h)
add_test(NAME navbox-sim.plot-fly
         COMMAND ${check} --png ${out}/fly.png --tum ${out}/fly_truth.tum --tum ${out}/fly_estimate.tum
                 --tum ${out}/fly_reference.tum
                 --standalone ${scripts}/plot_fly.py ${out}/fly.json ${out}/fly-again.png
                 -- $<TARGET_FILE:navbox-sim> fly --mission square --json ${out}/fly.json
                    --plot ${out}/fly.png --tum ${out}/fly)
# No --json: the report goes beside the PNG (montecarlo.json).
add_test(NAME navbox-sim.plot-montecarlo
         COMMAND ${check} --png ${out}/montecarlo.png
                 --standalone ${scripts}/plot_montecarlo.py ${out}/montecarlo.json ${out}/montecarlo-again.png
                 -- $<TARGET_FILE:navbox-sim> montecarlo --quick --runs 1 --duration 5 --threads 2
                    --plot ${out}/montecarlo.png)
set_tests_properties(navbox-sim.plot-flight navbox-sim.plot-lr24h navbox-sim.plot-fly navbox-sim.plot-montecarlo
                     PROPERTIES TIMEOUT 120)

foreach(script plot_flight plot_landmark plot_fly plot_montecarlo)
  add_test(NAME plots.${script}-help COMMAND ${NAVBOX_PYTHON} ${scripts}/${script}.py --help)
endforeach()
add_test(NAME plots.plot_latency-help COMMAND ${NAVBOX_PYTHON} ${PROJECT_SOURCE_DIR}/tools/latency/plot_latency.py --help)
