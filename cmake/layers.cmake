# The layers of src/ahtsim, bottom first. This list is the one place the order is written:
# CMakeLists.txt makes one library per layer, each linking the layer before it, and
# cmake/check_layers.cmake fails the build when a file includes a header of a layer after
# its own (an upward edge). `core` is the files directly in src/ahtsim (error.h and the
# generated version.h); every other layer is the folder of that name.
#
#   model     Model data, field paths, validation
#   laws      pure force laws (exponential/linear joints, Hunt–Crossley, IMU)
#   numerics  splines, filters, resampling, spectra, peaks (numerics/scalar_function.h
#             evaluates the model's function data, so it sits above model)
#   motion    base motions, head loads
#   engine    engines, recorder, run results
#   inverse   inverse kinematics and dynamics, external loads, model coordinates
#   analysis  contact onset angles, peak explanations, IMU signal analysis
#   shaker    the shaker's arm, its motion and kinetics
#   injury    thresholds and injury regions, published thresholds of the SPEC §14.2 criteria
#   anatomy   meshes, registration, model building
#   study     Monte Carlo studies (resolved model and shaker in, trials out)
#   identify  parameter identification (resolved model and measured data in)
#   report    HTML pages
#   io        every file format (reads into and writes from the layers below)
#   tools     OpenSim-style tools run from setup files; they load inputs through io
#   cli       the command line
set(AHTSIM_LAYERS
    core model laws numerics motion engine inverse analysis shaker injury anatomy study
    identify report io tools cli)
