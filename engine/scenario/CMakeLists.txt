# The scenario manager's DEVS models (Actor, ScenarioGenerator, Executor, Integrator, …).
scn_add_library(scn_scenario SOURCES src/models.cpp src/condition.cpp DEPS scn::scn_devs)
