# Latency benchmark at 100 Hz: the control task heli-bench flies while it measures message
# latency of the distributed system (plant, sensors, controller at 100 Hz). Gentle but real:
# hover at trim with +-2 deg doublets repeating on every channel, so the ADRC works all the time.
# Each channel: +2 deg for 1.5 s, -2 deg for 1.5 s, 1.5 s at trim (a 4.5 s cycle, 13 doublets,
# all done by 57.8 s); roll starts at 0.2 s, pitch at 0.5 s, yaw at 0.8 s, so a 1 s run
# (heli-bench --duration overrides duration_s) has moved all three. A doublet is written as
# three steps (+2, -4, +2 deg) rather than a doublet segment because summary.json measures
# step segments only: overshoot, settling and steady-state error of every edge.
# No criteria: the run passes (exit 0) when it completes without diverging.
# Controller and sensors: bench_100hz.yaml, tuned.yaml and default.yaml moved to 100 Hz for this
# benchmark (not flight presets; how, in their headers).
# RK4 at a 10 ms step is still accurate here: the same run with the plant at 1000 Hz (controller
# and sensors at 100 Hz) gives the same attitude within 0.003 deg.
name: bench_hover_100hz
description: Hover at trim, +-2 deg doublets repeating on roll, pitch and yaw (staggered), 100 Hz, for heli-bench
duration_s: 60.0
rates: {plant_hz: 100, controller_hz: 100, record_hz: 100}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/bench_100hz.yaml
controller: ../config/controller/bench_100hz.yaml
references:
  roll:
    - {type: step, t_start_s: 0.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 1.7, amplitude_deg: -4.0}
    - {type: step, t_start_s: 3.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 4.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 6.2, amplitude_deg: -4.0}
    - {type: step, t_start_s: 7.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 9.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 10.7, amplitude_deg: -4.0}
    - {type: step, t_start_s: 12.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 13.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 15.2, amplitude_deg: -4.0}
    - {type: step, t_start_s: 16.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 18.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 19.7, amplitude_deg: -4.0}
    - {type: step, t_start_s: 21.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 22.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 24.2, amplitude_deg: -4.0}
    - {type: step, t_start_s: 25.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 27.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 28.7, amplitude_deg: -4.0}
    - {type: step, t_start_s: 30.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 31.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 33.2, amplitude_deg: -4.0}
    - {type: step, t_start_s: 34.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 36.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 37.7, amplitude_deg: -4.0}
    - {type: step, t_start_s: 39.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 40.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 42.2, amplitude_deg: -4.0}
    - {type: step, t_start_s: 43.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 45.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 46.7, amplitude_deg: -4.0}
    - {type: step, t_start_s: 48.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 49.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 51.2, amplitude_deg: -4.0}
    - {type: step, t_start_s: 52.7, amplitude_deg: 2.0}
    - {type: step, t_start_s: 54.2, amplitude_deg: 2.0}
    - {type: step, t_start_s: 55.7, amplitude_deg: -4.0}
    - {type: step, t_start_s: 57.2, amplitude_deg: 2.0}
  pitch:
    - {type: step, t_start_s: 0.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 2.0, amplitude_deg: -4.0}
    - {type: step, t_start_s: 3.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 5.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 6.5, amplitude_deg: -4.0}
    - {type: step, t_start_s: 8.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 9.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 11.0, amplitude_deg: -4.0}
    - {type: step, t_start_s: 12.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 14.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 15.5, amplitude_deg: -4.0}
    - {type: step, t_start_s: 17.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 18.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 20.0, amplitude_deg: -4.0}
    - {type: step, t_start_s: 21.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 23.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 24.5, amplitude_deg: -4.0}
    - {type: step, t_start_s: 26.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 27.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 29.0, amplitude_deg: -4.0}
    - {type: step, t_start_s: 30.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 32.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 33.5, amplitude_deg: -4.0}
    - {type: step, t_start_s: 35.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 36.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 38.0, amplitude_deg: -4.0}
    - {type: step, t_start_s: 39.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 41.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 42.5, amplitude_deg: -4.0}
    - {type: step, t_start_s: 44.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 45.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 47.0, amplitude_deg: -4.0}
    - {type: step, t_start_s: 48.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 50.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 51.5, amplitude_deg: -4.0}
    - {type: step, t_start_s: 53.0, amplitude_deg: 2.0}
    - {type: step, t_start_s: 54.5, amplitude_deg: 2.0}
    - {type: step, t_start_s: 56.0, amplitude_deg: -4.0}
    - {type: step, t_start_s: 57.5, amplitude_deg: 2.0}
  yaw:
    - {type: step, t_start_s: 0.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 2.3, amplitude_deg: -4.0}
    - {type: step, t_start_s: 3.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 5.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 6.8, amplitude_deg: -4.0}
    - {type: step, t_start_s: 8.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 9.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 11.3, amplitude_deg: -4.0}
    - {type: step, t_start_s: 12.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 14.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 15.8, amplitude_deg: -4.0}
    - {type: step, t_start_s: 17.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 18.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 20.3, amplitude_deg: -4.0}
    - {type: step, t_start_s: 21.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 23.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 24.8, amplitude_deg: -4.0}
    - {type: step, t_start_s: 26.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 27.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 29.3, amplitude_deg: -4.0}
    - {type: step, t_start_s: 30.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 32.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 33.8, amplitude_deg: -4.0}
    - {type: step, t_start_s: 35.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 36.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 38.3, amplitude_deg: -4.0}
    - {type: step, t_start_s: 39.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 41.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 42.8, amplitude_deg: -4.0}
    - {type: step, t_start_s: 44.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 45.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 47.3, amplitude_deg: -4.0}
    - {type: step, t_start_s: 48.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 50.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 51.8, amplitude_deg: -4.0}
    - {type: step, t_start_s: 53.3, amplitude_deg: 2.0}
    - {type: step, t_start_s: 54.8, amplitude_deg: 2.0}
    - {type: step, t_start_s: 56.3, amplitude_deg: -4.0}
    - {type: step, t_start_s: 57.8, amplitude_deg: 2.0}
