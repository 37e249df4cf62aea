# heli_sim: see the folder's headers.
