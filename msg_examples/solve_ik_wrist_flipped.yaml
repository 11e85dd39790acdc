# SolveIK request for the pose of (10, 45, -60, -30, -45, 30) deg: theta5 < 0, so the paper's
# four are OUT_OF_REACH and the four wrist-flipped ones (entries 4-7) are valid: success true.
pose:
  header:
    frame_id: base_link
  pose:
    position: {x: 0.42002112670554836, y: 0.14586256141192605, z: 0.4413612559023519}
    orientation: {x: -0.49240387650610407, y: 0.08682408883346511, z: 0.7116910730409295, w: 0.49345295272584044}
