# Design f (Fig. 14): a fat box finger.
name: f-fat
length: 0.1
width: 0.03
depth: 0.03
