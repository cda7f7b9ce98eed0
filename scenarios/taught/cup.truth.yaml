# Ground truth for evaluation only (never read by the robot): the model
# frame O's pose in the object's MJCF body at the scan.
body: cup_2
p_BO_m: [-7.2380685115502885e-06, -4.000027628570102e-09, 0.0052151999803120574]
quat_BO_wxyz: [9.81000108846213e-08, -0.00070402507822210603, -6.9064845406299204e-11, 0.99999975217430914]
