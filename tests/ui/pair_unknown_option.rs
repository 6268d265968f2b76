symdyn_macros::pair!(path = "bad_pair.yaml", parms = runtime);

fn main() {}
