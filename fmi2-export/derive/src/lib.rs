//! `#[derive(Fmi2Model)]`: turns a model struct's declared variables into the
//! `fmi2_export::Variables` implementation (static variable table for modelDescription.xml and
//! value-reference dispatch for get/set) and a `Default` that applies the start values.
//!
//! Struct attribute: `#[fmi2(model_identifier = "moc", stop_time = 2.0, step_size = 1e-3)]`
//! (`start_time` defaults to 0; the DefaultExperiment is written only if `stop_time` is given).
//! Field attribute: `#[var(causality = "parameter", variability = "fixed", initial = "exact",
//! unit = "m", display_unit = "deg", start = 1.0, min = 0.0, max = 2.0, name = "a.b",
//! description = "...", depends_on = ["input_name"], initial_depends_on = ["input_name"])]`;
//! the description defaults to the field's doc comment. `depends_on` lists the inputs an
//! output depends on directly at communication points (and so also at initialization);
//! `initial_depends_on` the further inputs it depends on only in initialization mode. Every
//! initial unknown also depends on the parameters: with neither list it depends on the
//! parameters only. Fields without `#[var]` are internal state (`Default` at start).
//! Value references are the declaration order of the variables, from 0.

use proc_macro::TokenStream;
use proc_macro2::{Span, TokenStream as Tokens};
use quote::{format_ident, quote};
use syn::{parse_macro_input, spanned::Spanned, Data, DeriveInput, Error, Expr, Fields, Lit, LitStr};

#[derive(Clone, Copy, PartialEq)]
enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

struct Variable {
    field: syn::Ident,
    base: BaseType,
    name: String,
    description: String,
    causality: String,
    variability: String,
    initial: Option<String>,
    unit: Option<String>,
    display_unit: Option<String>,
    start: Option<Expr>,
    min: Option<Expr>,
    max: Option<Expr>,
    depends_on: Vec<String>,
    initial_depends_on: Vec<String>,
    span: Span,
}

fn base_type(ty: &syn::Type) -> Option<BaseType> {
    let syn::Type::Path(path) = ty else { return None };
    match path.path.segments.last()?.ident.to_string().as_str() {
        "f64" => Some(BaseType::Real),
        "i32" => Some(BaseType::Integer),
        "bool" => Some(BaseType::Boolean),
        "String" => Some(BaseType::String),
        _ => None,
    }
}

fn doc_text(attrs: &[syn::Attribute]) -> String {
    let lines: Vec<String> = attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                Expr::Lit(syn::ExprLit { lit: Lit::Str(s), .. }) => Some(s.value().trim().to_owned()),
                _ => None,
            },
            _ => None,
        })
        .filter(|l| !l.is_empty())
        .collect();
    lines.join(" ")
}

fn string_list(expr: &Expr) -> syn::Result<Vec<String>> {
    let Expr::Array(array) = expr else {
        return Err(Error::new(expr.span(), "expected a list like [\"input_a\", \"input_b\"]"));
    };
    array
        .elems
        .iter()
        .map(|e| match e {
            Expr::Lit(syn::ExprLit { lit: Lit::Str(s), .. }) => Ok(s.value()),
            Expr::Path(p) if p.path.get_ident().is_some() => Ok(p.path.get_ident().unwrap().to_string()),
            other => Err(Error::new(other.span(), "expected a variable name")),
        })
        .collect()
}

fn parse_variable(field: &syn::Field, attr: &syn::Attribute) -> syn::Result<Variable> {
    let ident = field.ident.clone().ok_or_else(|| Error::new(field.span(), "named fields only"))?;
    let base = base_type(&field.ty)
        .ok_or_else(|| Error::new(field.ty.span(), "FMI variables must be f64, i32, bool or String"))?;
    let mut v = Variable {
        name: ident.to_string(),
        field: ident,
        base,
        description: doc_text(&field.attrs),
        causality: "local".into(),
        variability: String::new(),
        initial: None,
        unit: None,
        display_unit: None,
        start: None,
        min: None,
        max: None,
        depends_on: Vec::new(),
        initial_depends_on: Vec::new(),
        span: field.span(),
    };
    attr.parse_nested_meta(|meta| {
        let key = meta.path.get_ident().map(|i| i.to_string()).unwrap_or_default();
        let text = |meta: &syn::meta::ParseNestedMeta| -> syn::Result<String> {
            Ok(meta.value()?.parse::<LitStr>()?.value())
        };
        match key.as_str() {
            "causality" => v.causality = text(&meta)?,
            "variability" => v.variability = text(&meta)?,
            "initial" => v.initial = Some(text(&meta)?),
            "unit" => v.unit = Some(text(&meta)?),
            "display_unit" => v.display_unit = Some(text(&meta)?),
            "name" => v.name = text(&meta)?,
            "description" => v.description = text(&meta)?,
            "start" => v.start = Some(meta.value()?.parse()?),
            "min" => v.min = Some(meta.value()?.parse()?),
            "max" => v.max = Some(meta.value()?.parse()?),
            "depends_on" => v.depends_on = string_list(&meta.value()?.parse()?)?,
            "initial_depends_on" => v.initial_depends_on = string_list(&meta.value()?.parse()?)?,
            _ => return Err(meta.error(format!("unknown var attribute '{key}'"))),
        }
        Ok(())
    })?;
    complete_defaults(&mut v)?;
    Ok(v)
}

/// FMI 2.0 defaults and rules for causality/variability/initial/start (sec. 2.2.7).
fn complete_defaults(v: &mut Variable) -> syn::Result<()> {
    let err = |m: String| Err(Error::new(v.span, m));
    if !["parameter", "calculatedParameter", "input", "output", "local", "independent"].contains(&v.causality.as_str()) {
        return err(format!("unknown causality '{}'", v.causality));
    }
    if v.variability.is_empty() {
        v.variability = match (v.causality.as_str(), v.base) {
            ("parameter" | "calculatedParameter", _) => "fixed",
            (_, BaseType::Real) => "continuous",
            _ => "discrete",
        }
        .into();
    }
    if !["constant", "fixed", "tunable", "discrete", "continuous"].contains(&v.variability.as_str()) {
        return err(format!("unknown variability '{}'", v.variability));
    }
    if v.base != BaseType::Real && v.variability == "continuous" {
        return err("only Real variables can be continuous".into());
    }
    let parameter_like = matches!(v.causality.as_str(), "parameter" | "calculatedParameter");
    if parameter_like != matches!(v.variability.as_str(), "fixed" | "tunable") {
        return err(format!("causality '{}' does not go with variability '{}'", v.causality, v.variability));
    }
    let default_initial = match (v.causality.as_str(), v.variability.as_str()) {
        ("parameter", _) => Some("exact"),
        ("input" | "independent", _) => None,
        (_, "constant") => Some("exact"),
        _ => Some("calculated"),
    };
    match (&v.initial, default_initial) {
        (None, d) => v.initial = d.map(String::from),
        (Some(_), None) => return err(format!("causality '{}' must not have an initial attribute", v.causality)),
        (Some(i), Some(_)) if !["exact", "approx", "calculated"].contains(&i.as_str()) => {
            return err(format!("unknown initial '{i}'"))
        }
        _ => {}
    }
    let needs_start = v.causality == "input" || matches!(v.initial.as_deref(), Some("exact" | "approx"));
    match (needs_start, v.start.is_some()) {
        (true, false) => return err(format!("'{}' needs a start value", v.name)),
        (false, true) => return err(format!("'{}' must not have a start value (initial calculated)", v.name)),
        _ => {}
    }
    if v.display_unit.is_some() && v.unit.is_none() {
        return err("display_unit needs a unit".into());
    }
    if !(v.depends_on.is_empty() && v.initial_depends_on.is_empty()) && v.causality != "output" {
        return err("depends_on and initial_depends_on are for outputs".into());
    }
    if let Some(dep) = v.initial_depends_on.iter().find(|d| v.depends_on.contains(d)) {
        return err(format!("'{dep}' is in depends_on already, which holds at initialization too"));
    }
    Ok(())
}

fn opt_str(s: &Option<String>) -> Tokens {
    match s {
        Some(s) => quote!(::core::option::Option::Some(#s)),
        None => quote!(::core::option::Option::None),
    }
}

fn opt_real(e: &Option<Expr>) -> Tokens {
    match e {
        Some(e) => quote!(::core::option::Option::Some((#e) as f64)),
        None => quote!(::core::option::Option::None),
    }
}

fn enum_variant(text: &str) -> syn::Ident {
    let mut chars = text.chars();
    let first = chars.next().map(|c| c.to_ascii_uppercase()).unwrap_or('X');
    format_ident!("{}", format!("{first}{}", chars.as_str()))
}

/// FNV-1a, twice with different offsets, for a 128-bit GUID of the declarations.
fn guid(text: &str) -> String {
    let fnv = |offset: u64| {
        text.bytes().fold(offset, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
    };
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

fn expand(input: DeriveInput) -> syn::Result<Tokens> {
    let ty = &input.ident;
    let Data::Struct(data) = &input.data else {
        return Err(Error::new(input.span(), "Fmi2Model needs a struct"));
    };
    let Fields::Named(fields) = &data.fields else {
        return Err(Error::new(input.span(), "Fmi2Model needs named fields"));
    };

    let mut model_identifier = None;
    let (mut start_time, mut stop_time, mut step_size): (Option<Expr>, Option<Expr>, Option<Expr>) = (None, None, None);
    for attr in input.attrs.iter().filter(|a| a.path().is_ident("fmi2")) {
        attr.parse_nested_meta(|meta| {
            let key = meta.path.get_ident().map(|i| i.to_string()).unwrap_or_default();
            match key.as_str() {
                "model_identifier" => model_identifier = Some(meta.value()?.parse::<LitStr>()?.value()),
                "start_time" => start_time = Some(meta.value()?.parse()?),
                "stop_time" => stop_time = Some(meta.value()?.parse()?),
                "step_size" => step_size = Some(meta.value()?.parse()?),
                _ => return Err(meta.error(format!("unknown fmi2 attribute '{key}'"))),
            }
            Ok(())
        })?;
    }
    let model_identifier =
        model_identifier.ok_or_else(|| Error::new(input.span(), "missing #[fmi2(model_identifier = \"...\")]"))?;
    let description = doc_text(&input.attrs);
    let default_experiment = match (&stop_time, &step_size) {
        (Some(stop), step) => {
            let start = start_time.as_ref().map(|e| quote!(#e)).unwrap_or(quote!(0.0));
            let step = step.as_ref().map(|e| quote!(#e)).unwrap_or(quote!(0.01));
            quote!(::core::option::Option::Some(((#start) as f64, (#stop) as f64, (#step) as f64)))
        }
        (None, _) => quote!(::core::option::Option::None),
    };

    let mut variables = Vec::new();
    let mut internal = Vec::new();
    for field in &fields.named {
        match field.attrs.iter().find(|a| a.path().is_ident("var")) {
            Some(attr) => variables.push(parse_variable(field, attr)?),
            None => internal.push(field.ident.clone().unwrap()),
        }
    }
    for v in &variables {
        for dep in v.depends_on.iter().chain(&v.initial_depends_on) {
            if !variables.iter().any(|o| &o.name == dep && o.causality == "input") {
                return Err(Error::new(v.span, format!("depends_on: '{dep}' is not an input of this model")));
            }
        }
        if variables.iter().filter(|o| o.name == v.name).count() > 1 {
            return Err(Error::new(v.span, format!("variable name '{}' declared twice", v.name)));
        }
    }

    let infos = variables.iter().enumerate().map(|(vr, v)| {
        let vr = vr as u32;
        let name = &v.name;
        let description = &v.description;
        let base = format_ident!("{}", match v.base {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        });
        let causality = enum_variant(&v.causality);
        let variability = enum_variant(&v.variability);
        let initial = match &v.initial {
            Some(i) => {
                let i = enum_variant(i);
                quote!(::core::option::Option::Some(::fmi2_export::Initial::#i))
            }
            None => quote!(::core::option::Option::None),
        };
        let start = match (&v.start, v.base) {
            (None, _) => quote!(::core::option::Option::None),
            (Some(e), BaseType::Real) => quote!(::core::option::Option::Some(::fmi2_export::Start::Real((#e) as f64))),
            (Some(e), BaseType::Integer) => quote!(::core::option::Option::Some(::fmi2_export::Start::Integer(#e))),
            (Some(e), BaseType::Boolean) => quote!(::core::option::Option::Some(::fmi2_export::Start::Boolean(#e))),
            (Some(e), BaseType::String) => quote!(::core::option::Option::Some(::fmi2_export::Start::String(#e))),
        };
        let unit = opt_str(&v.unit);
        let display_unit = opt_str(&v.display_unit);
        let (min, max) = (opt_real(&v.min), opt_real(&v.max));
        let deps = &v.depends_on;
        let initial_deps = &v.initial_depends_on;
        quote! {
            ::fmi2_export::VariableInfo {
                name: #name,
                value_reference: #vr,
                base_type: ::fmi2_export::BaseType::#base,
                causality: ::fmi2_export::Causality::#causality,
                variability: ::fmi2_export::Variability::#variability,
                initial: #initial,
                description: #description,
                unit: #unit,
                display_unit: #display_unit,
                start: #start,
                min: #min,
                max: #max,
                depends_on: &[#(#deps),*],
                initial_depends_on: &[#(#initial_deps),*],
            }
        }
    });
    let count = variables.len();

    let arms = |base: BaseType, get: bool| -> Vec<Tokens> {
        variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.base == base)
            .map(|(vr, v)| {
                let vr = vr as u32;
                let f = &v.field;
                match (get, base) {
                    (true, BaseType::String) => quote!(#vr => ::core::option::Option::Some(self.#f.as_str()),),
                    (true, _) => quote!(#vr => ::core::option::Option::Some(self.#f),),
                    (false, BaseType::String) => quote!(#vr => { self.#f = value.to_owned(); true }),
                    (false, _) => quote!(#vr => { self.#f = value; true }),
                }
            })
            .collect()
    };
    let (get_real, set_real) = (arms(BaseType::Real, true), arms(BaseType::Real, false));
    let (get_int, set_int) = (arms(BaseType::Integer, true), arms(BaseType::Integer, false));
    let (get_bool, set_bool) = (arms(BaseType::Boolean, true), arms(BaseType::Boolean, false));
    let (get_str, set_str) = (arms(BaseType::String, true), arms(BaseType::String, false));

    let finite_checks = variables.iter().enumerate().filter(|(_, v)| v.base == BaseType::Real && v.causality == "output").map(|(vr, v)| {
        let vr = vr as u32;
        let f = &v.field;
        quote!(if !self.#f.is_finite() { return ::core::option::Option::Some(#vr); })
    });

    let defaults = variables.iter().map(|v| {
        let f = &v.field;
        match (&v.start, v.base) {
            (Some(e), BaseType::Real) => quote!(#f: (#e) as f64,),
            (Some(e), BaseType::String) => quote!(#f: ::std::string::String::from(#e),),
            (Some(e), _) => quote!(#f: #e,),
            (None, _) => quote!(#f: ::core::default::Default::default(),),
        }
    });
    let guid = guid(&format!("{model_identifier}|{}", quote!(#input)));

    Ok(quote! {
        impl ::fmi2_export::Variables for #ty {
            const MODEL_IDENTIFIER: &'static str = #model_identifier;
            const DESCRIPTION: &'static str = #description;
            const GUID: &'static str = #guid;
            const DEFAULT_EXPERIMENT: ::core::option::Option<(f64, f64, f64)> = #default_experiment;

            fn variables() -> &'static [::fmi2_export::VariableInfo] {
                static VARIABLES: [::fmi2_export::VariableInfo; #count] = [#(#infos),*];
                &VARIABLES
            }
            #[inline]
            #[allow(unreachable_patterns)]
            fn get_real(&self, vr: u32) -> ::core::option::Option<f64> {
                match vr { #(#get_real)* _ => ::core::option::Option::None }
            }
            #[inline]
            #[allow(unreachable_patterns, unused_variables)]
            fn set_real(&mut self, vr: u32, value: f64) -> bool {
                match vr { #(#set_real)* _ => false }
            }
            #[inline]
            #[allow(unreachable_patterns)]
            fn get_integer(&self, vr: u32) -> ::core::option::Option<i32> {
                match vr { #(#get_int)* _ => ::core::option::Option::None }
            }
            #[inline]
            #[allow(unreachable_patterns, unused_variables)]
            fn set_integer(&mut self, vr: u32, value: i32) -> bool {
                match vr { #(#set_int)* _ => false }
            }
            #[inline]
            #[allow(unreachable_patterns)]
            fn get_boolean(&self, vr: u32) -> ::core::option::Option<bool> {
                match vr { #(#get_bool)* _ => ::core::option::Option::None }
            }
            #[inline]
            #[allow(unreachable_patterns, unused_variables)]
            fn set_boolean(&mut self, vr: u32, value: bool) -> bool {
                match vr { #(#set_bool)* _ => false }
            }
            #[inline]
            #[allow(unreachable_patterns)]
            fn get_string(&self, vr: u32) -> ::core::option::Option<&str> {
                match vr { #(#get_str)* _ => ::core::option::Option::None }
            }
            #[inline]
            #[allow(unreachable_patterns, unused_variables)]
            fn set_string(&mut self, vr: u32, value: &str) -> bool {
                match vr { #(#set_str)* _ => false }
            }
            #[inline]
            fn non_finite_output(&self) -> ::core::option::Option<u32> {
                #(#finite_checks)*
                ::core::option::Option::None
            }
        }

        impl ::core::default::Default for #ty {
            fn default() -> Self {
                #ty {
                    #(#defaults)*
                    #(#internal: ::core::default::Default::default(),)*
                }
            }
        }
    })
}

#[proc_macro_derive(Fmi2Model, attributes(fmi2, var))]
pub fn derive_fmi2_model(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    expand(input).unwrap_or_else(Error::into_compile_error).into()
}
