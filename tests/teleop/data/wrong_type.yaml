scene: scenes/workcell.xml
duration_s: long
