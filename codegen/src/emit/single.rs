//! `f32` code from the `f64` code's tokens ([`ScalarType::F32`](super::ScalarType::F32)):
//! every `f64` type becomes `f32`, every floating-point literal the nearest
//! `f32` written in its shortest form, and `f64` in doc text `f32`. The
//! bodies are the `f64` module's, operation for operation (the same counts);
//! only the batched `sin_cos` differs (a float32 kernel, [`super::trig_f32`]),
//! and it is not passed through here.

use proc_macro2::{Group, Ident, Literal, Punct, TokenStream, TokenTree};

/// `tokens` in `f32`.
pub(crate) fn to_f32(tokens: TokenStream) -> TokenStream {
    let mut out = Vec::new();
    // The previous token was a `.`: a literal after it is a tuple index (`a.0.1`).
    let mut after_dot = false;
    for tree in tokens {
        let next = match tree {
            TokenTree::Group(g) => {
                let mut group = Group::new(g.delimiter(), to_f32(g.stream()));
                group.set_span(g.span());
                TokenTree::Group(group)
            }
            TokenTree::Ident(i) if i == "f64" => TokenTree::Ident(Ident::new("f32", i.span())),
            TokenTree::Literal(l) if !after_dot => TokenTree::Literal(literal(l)),
            other => other,
        };
        after_dot = matches!(&next, TokenTree::Punct(p) if is_dot(p));
        out.push(next);
    }
    out.into_iter().collect()
}

fn is_dot(p: &Punct) -> bool {
    p.as_char() == '.'
}

/// A literal in `f32`: a float its nearest `f32`, a string with `f64` read as `f32`.
fn literal(l: Literal) -> Literal {
    let text = l.to_string();
    // A string, raw (`r"..."`, as `///` comments become) or not.
    if text.starts_with('"') || text.starts_with('r') {
        return match syn::parse_str::<syn::LitStr>(&text) {
            Ok(s) if s.value().contains("f64") => {
                let mut new = Literal::string(&s.value().replace("f64", "f32"));
                new.set_span(l.span());
                new
            }
            _ => l,
        };
    }
    let float = !text.starts_with("0x")
        && !text.starts_with('\'')
        && !text.starts_with('b')
        && text.contains(['.', 'e', 'E'])
        && !text.ends_with("usize")
        && !text.ends_with("u64");
    match text.replace('_', "").parse::<f64>() {
        Ok(v) if float && (v as f32).is_finite() => {
            let mut new = Literal::f32_unsuffixed(v as f32);
            new.set_span(l.span());
            new
        }
        _ => l,
    }
}

#[cfg(test)]
mod tests {
    use quote::quote;

    use super::to_f32;

    /// Types, literals (to their nearest `f32`, shortest), docs and tuple
    /// indices.
    #[test]
    fn types_literals_and_docs_become_f32() {
        let t = quote! {
            /// An `f64` doc.
            pub fn f(x: &[f64; 3], p: Pair) -> f64 { x[0] * 0.020299999999999985 + -1.5e-3 + p.0.1 + f64::NAN + 2.0 }
        };
        let text = to_f32(t).to_string();
        assert!(text.contains("An `f32` doc."), "{text}");
        assert!(text.contains("x : & [f32 ; 3]"), "{text}");
        assert!(text.contains("-> f32"), "{text}");
        assert!(text.contains("0.0203 "), "{text}");
        assert!(text.contains("0.0015 "), "{text}");
        assert!(text.contains("p . 0.1"), "{text}");
        assert!(text.contains("f32 :: NAN"), "{text}");
        assert!(text.contains("x [0]"), "{text}");
        assert!(!text.contains("f64"), "{text}");
    }
}
