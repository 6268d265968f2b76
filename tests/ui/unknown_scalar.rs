symdyn_macros::robot!(path = "good.yaml", scalar = f16);

fn main() {}
