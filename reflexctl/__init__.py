"""reflexctl: delayed spinal reflex controllers for a muscle-driven MuJoCo horse, tuned by CMA-ES."""

__version__ = "0.1.0"
