# The built-in table scene (the object alone on a 0.5 x 0.5 m table) with the README's example gripper, so that
# planning, the simulation and the report see its body, and optimize exports its fingers with their mount.
name: table-example-gripper
table: {size: [0.5, 0.5, 0.02]}
target: {pose: stable}
gripper: ../grippers/example.yaml
