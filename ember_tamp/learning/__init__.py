"""The EMBER learner: f_enc, f_dec, f_T, f_R^k, f_Q^k, latent MPC (Eq. 5) and Algorithm 1.

- :mod:`.config` the hyper-parameters (defaults are the paper's), read from YAML.
- :mod:`.models` the networks, named after the paper's symbols.
- :mod:`.losses` one function per equation (1-4).
- :mod:`.mpc` action selection (Eq. 5) and the comparison methods' variants of it.
- :mod:`.dataset` the on-disk dataset D of episodes.
- :mod:`.checkpoint` weights in safetensors with JSON metadata.
- :mod:`.policy` a learned skill as an executor: pixels in, actions out, stages tracked.
- :mod:`.trainer` Algorithm 1.
"""
