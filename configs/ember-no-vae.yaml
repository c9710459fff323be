# ember-no-vae (the paper's Qt-Opt-like comparison): per stage a CNN classifier and a CNN
# Q-function on the four cameras' pixels, no VAE, no dynamics; actions by the argmax of Q over
# m1 = 200 sampled actions. As in the paper it trains on the dataset D that EMBER collected,
# here the shipped weights' run (docs/journal.md, "A fifth session"):
#   ember-tamp train --all --config configs/ember-no-vae.yaml --run runs/ember-no-vae --dataset runs/ember-staged
# Narrower CNNs than EMBER's encoder and 400 updates per skill (EMBER's heads: 20 per trajectory,
# 2 400 or more per skill): what these two cores allow, about 0.2 s per stage and update.
method: ember-no-vae
channels: [16, 32, 64, 128]
hidden: 128
batch_size: 32
q_actions: 8
dataset_updates: 400
