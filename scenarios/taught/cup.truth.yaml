# Ground truth for evaluation only (never read by the robot): the model
# frame O's pose in the object's MJCF body at the scan.
body: cup_2
p_BO_m: [-7.2380685069983741e-06, -4.0000270873363775e-09, 0.0052151999803119464]
quat_BO_wxyz: [9.8100009617285469e-08, -0.00070402507822210593, -6.9064849101840415e-11, 0.99999975217430914]
