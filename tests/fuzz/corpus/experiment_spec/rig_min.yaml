identification:
  model: rig
