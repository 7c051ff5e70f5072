# The scene's target is the refrigerator, not a person: the mission command refuses it.
name: wrong_targets
scene: tiny
targets: [person]
onboard_config: ../../../../config/sil_onboard.yaml
