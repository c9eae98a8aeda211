# Example overrides for surround-sim --config (applied on top of --preset).
# Every key is optional; an unknown key or an out-of-range value is an error naming the key.
traffic:
  density: 22.0            # [veh/km] per main lane
  truck_fraction: 0.15     # [-]
ego:
  desired_speed: 29.0      # [m/s]
can:
  rate_hz: 100.0           # [Hz]
camera_render:
  pixel_noise: 4.0         # [grey levels] std
