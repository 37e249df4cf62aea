# heli_control: see the folder's headers.
