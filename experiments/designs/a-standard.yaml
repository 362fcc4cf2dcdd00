# The paper's hand-picked design a (Fig. 14): a standard box finger.
name: a-standard
length: 0.1
width: 0.025
depth: 0.02
