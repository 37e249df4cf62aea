# heli_metrics: see the folder's headers.
