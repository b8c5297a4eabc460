# conbe-dxl-sim: the simulated bus of the embedded default (no robot attached). The chain (ids,
# models, offsets) comes from hw_dynamixel.yaml, so the simulator and the driver always agree:
# 9 servos, DX-117 ids 1..7 (arm), RX-64 id 8 (head yaw), DX-117 id 9 (head pitch).
bus_config: hw_dynamixel.yaml  # relative to this file; --bus FILE overrides
baud_bps: 1000000              # bit/s, wire timing: 10 us per byte at 1 Mbps
wire_timing: true              # pace replies at the baud rate and return delay (false: instant)
echo: false                    # true: echo every instruction like a half-duplex adapter
return_delay_us: 500           # us, power-up return delay (factory 250 units = 500 us); the driver rewrites it
status_return_level: 2         # 0 PING only, 1 + READ, 2 all (factory)
physics:
  time_constant_s: 0.05        # s, first-order approach to the goal (capped at the moving speed)
  ambient_c: 30.0              # C, temperature at rest
  heat_c_per_load: 40.0        # C above ambient at full load, steady state
  thermal_time_constant_s: 60.0  # s
  supply_v: 14.8               # V, Table 3.1's recommended voltage
faults:                        # seeded fault injection (all off by default)
  seed: 1
  drop_reply_ratio: 0.0        # fraction of replies not sent
  corrupt_byte_ratio: 0.0      # fraction of replies with one byte flipped
  error_bit_ratio: 0.0         # fraction of replies with a spurious error bit
  error_bits_mask: 91          # which bits: voltage|angle|range|checksum|instruction (0x5B)
  vanish_id: -1                # a servo that stops answering at vanish_at_s for vanish_for_s; -1 none
  vanish_at_s: 0.0
  vanish_for_s: 1000000000.0
  overheat_id: -1              # a servo whose temperature jumps over its limit at overheat_at_s; -1 none
  overheat_at_s: 0.0
