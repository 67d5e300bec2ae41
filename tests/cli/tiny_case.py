"""The smallest valid case (a 2-D block of water, no walls) that the command-line tests edit."""
VALID = """[case]
dimension = 2
end_time = 0.01

[fluid]
max_speed = 2.0

[sph]
dp = 0.05

[[geometry]]
shape = "box"
kind = "fluid"
min = [0.0, 0.0]
max = [0.5, 0.5]
"""
