symdyn_macros::pair!(path = "no_such_pair.yaml");

fn main() {}
