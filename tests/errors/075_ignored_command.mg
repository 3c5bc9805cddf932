Animate
