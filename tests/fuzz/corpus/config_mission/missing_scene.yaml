# No such scene file.
name: missing_scene
scene: no_such_scene
targets: [person]
onboard_config: ../../../../config/sil_onboard.yaml
