symdyn_macros::pair!("bad_pair.yaml");

fn main() {}
