# Paper 001's press task with direct force reflection: the slave's measured wrist force crosses
# the link and is rendered as it arrives (press.feedback: force), so a delayed link closes a
# delayed force-feedback loop. The delay-sweep scenarios beside this file extend it.
extends: ../paper001_press_env2.yaml
press:
  feedback: force
link:
  channel: {delay_s: 0.0}
  passivity: none
expect:
  reached: true
  collisions: {max: 0}
  max_force_N: {max: 3.3}
