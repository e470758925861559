//! A well-formedness check of the SVG documents this module writes, without an XML crate: one
//! root `<svg xmlns="http://www.w3.org/2000/svg" …>` (after an optional XML declaration), every
//! element closed in order, attributes quoted, no stray `<`, `>` or bare `&` in text, comments
//! closed, and no non-finite number as an attribute value. Used by the tests of every figure.

/// `Ok(())` when `svg` passes the checks of the module docs, else what failed.
pub fn check_well_formed(svg: &str) -> Result<(), String> {
    let body = svg.trim_start();
    let body = if body.starts_with("<?xml") {
        &body[body.find("?>").ok_or("unclosed XML declaration")? + 2..]
    } else {
        body
    };
    if !body.trim_start().starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\"") {
        return Err("the document does not open with <svg xmlns=\"http://www.w3.org/2000/svg\"".into());
    }
    if svg.contains("NaN\"") || svg.contains("inf\"") {
        return Err("non-finite coordinate".into());
    }
    check_tree(body, "svg")
}

/// The element tree of `body` (after any prolog): exactly one root element named `root`,
/// every element closed in order, attributes quoted, no stray `<`, `>` or bare `&` in text,
/// comments closed. [`check_well_formed`] for SVG, `report.html` for its page.
pub fn check_tree(body: &str, root: &str) -> Result<(), String> {
    let mut stack: Vec<String> = Vec::new();
    let mut rest = body;
    let mut roots = 0;
    while let Some(i) = rest.find('<') {
        let text = &rest[..i];
        if text.contains('>') {
            return Err(format!("stray '>' in text: {text:?}"));
        }
        for (k, _) in text.match_indices('&') {
            let ent = &text[k..];
            if !["&amp;", "&lt;", "&gt;", "&quot;", "&apos;", "&#"].iter().any(|e| ent.starts_with(e)) {
                return Err(format!("bare '&' in text: {}", crate::truncate::truncate(ent, 20)));
            }
        }
        rest = &rest[i..];
        if rest.starts_with("<!--") {
            rest = &rest[rest.find("-->").ok_or("unclosed comment")? + 3..];
            continue;
        }
        let end = rest.find('>').ok_or("unclosed tag")?;
        let tag = &rest[1..end];
        rest = &rest[end + 1..];
        if tag.contains('<') {
            return Err(format!("'<' inside a tag: {tag}"));
        }
        if tag.matches('"').count() % 2 != 0 {
            return Err(format!("unbalanced quotes in <{tag}>"));
        }
        if let Some(name) = tag.strip_prefix('/') {
            let open = stack.pop().ok_or_else(|| format!("</{name}> closes nothing"))?;
            if open != name.trim() {
                return Err(format!("</{name}> closes <{open}>"));
            }
        } else {
            let name = tag.split(|c: char| c.is_whitespace() || c == '/').next().unwrap_or("").to_string();
            if name.is_empty() {
                return Err("empty tag".into());
            }
            if stack.is_empty() {
                roots += 1;
                if name != root {
                    return Err(format!("the root element is <{name}>, not <{root}>"));
                }
            }
            if !tag.ends_with('/') {
                stack.push(name);
            }
        }
    }
    if !rest.trim().is_empty() {
        return Err("text after the root".into());
    }
    if !stack.is_empty() {
        return Err(format!("unclosed elements: {stack:?}"));
    }
    if roots != 1 {
        return Err(format!("{roots} root elements, expected exactly one"));
    }
    Ok(())
}
