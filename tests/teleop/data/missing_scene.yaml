scene: scenes/no_such_scene.xml
duration_s: 2
