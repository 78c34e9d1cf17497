"""Qt-free, serial-free core: angles, plan, session files, model, solver, simulator."""
