symdyn_macros::pair!(path = "bad_pair.yaml", params = runtime);

fn main() {}
