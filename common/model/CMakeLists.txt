# heli_model: see the folder's headers.
