# unit.launch.run_progress: heli-launch's live line read from a growing heartbeats.csv.
heli_add_test(unit.launch.run_progress SOURCES test_run_progress.cpp LIBS heli_launch_progress)
