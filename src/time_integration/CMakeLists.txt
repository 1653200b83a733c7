flexb_module(NAME time_integration SOURCES time_integration.cpp stepper.cpp step_control.cpp recorder.cpp radau.cpp run_core.cpp target.cpp
             USES dynamic_equations linear_solvers linear_algebra contracts)
