# The shipped heads' recipe (weights/grounding.safetensors, its metadata's config) with the
# tasks' chains added: 40 episodes per task on the train objects, 4 on the validation objects.
chains: 40
val_chains: 4
