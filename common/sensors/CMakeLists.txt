# heli_sensors: see the folder's headers.
