//! Shared by the writer tests: a small quick-xml reader of the written
//! `modelDescription.xml` into a tree of elements.
#![allow(dead_code)]

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

/// A parsed element: name, attributes in document order, children.
#[derive(Debug)]
pub struct Node {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Node>,
}

impl Node {
    pub fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
    pub fn keys(&self) -> Vec<&str> {
        self.attrs.iter().map(|(k, _)| k.as_str()).collect()
    }
    pub fn child_names(&self) -> Vec<&str> {
        self.children.iter().map(|c| c.name.as_str()).collect()
    }
    pub fn child(&self, name: &str) -> &Node {
        self.children
            .iter()
            .find(|c| c.name == name)
            .unwrap_or_else(|| panic!("<{}> has no <{name}>", self.name))
    }
}

fn node(e: &BytesStart) -> Node {
    let attrs = e
        .attributes()
        .map(|a| {
            let a = a.expect("well-formed attribute");
            let v = a
                .normalized_value(XmlVersion::Implicit1_0)
                .expect("valid escapes");
            (a.key.as_ref().to_string(), v.into_owned())
        })
        .collect();
    Node {
        name: e.name().as_ref().to_string(),
        attrs,
        children: vec![],
    }
}

/// [`parse`] of a whole written `modelDescription.xml`: checks the XML
/// declaration, the root element and the trailing newline.
pub fn parse_document(xml: &str) -> Node {
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"));
    assert!(xml.ends_with("</fmiModelDescription>\n"));
    let root = parse(xml);
    assert_eq!(root.name, "fmiModelDescription");
    root
}

/// Parses `xml` into its root element; panics on text content or bad nesting.
pub fn parse(xml: &str) -> Node {
    let mut r = Reader::from_str(xml);
    let mut stack: Vec<Node> = vec![];
    let mut root = None;
    let mut saw_decl = false;
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Decl(_) => saw_decl = true,
            Event::Start(e) => stack.push(node(&e)),
            Event::Empty(e) => {
                let n = node(&e);
                match stack.last_mut() {
                    Some(p) => p.children.push(n),
                    None => root = Some(n),
                }
            }
            Event::End(_) => {
                let n = stack.pop().expect("balanced tags");
                match stack.last_mut() {
                    Some(p) => p.children.push(n),
                    None => root = Some(n),
                }
            }
            Event::Text(t) => assert!(t.trim_ascii().is_empty(), "unexpected text {t:?}"),
            Event::Eof => break,
            e => panic!("unexpected event {e:?}"),
        }
    }
    assert!(saw_decl, "XML declaration missing");
    assert!(stack.is_empty());
    root.expect("a root element")
}
