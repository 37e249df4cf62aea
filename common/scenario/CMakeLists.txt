# heli_scenario: see the folder's headers.
