//! No output on the host's stderr (issue 15, defect 11): the loaders check
//! what they read before the `gltf` crate can panic on it, so a contained
//! panic's message never reaches the panic hook. A hook installed here
//! counts every panic while thousands of mutated documents are loaded.
//! (Its own test binary: the panic hook is process-wide.)

#[path = "common/data.rs"]
mod data;

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use posewarp::io::{bvh, gltf, gltf_insert};
use serde_json::{Value, json};

static PANICS: AtomicUsize = AtomicUsize::new(0);
static FIRST: Mutex<String> = Mutex::new(String::new());

fn install_hook() {
    std::panic::set_hook(Box::new(|info| {
        if PANICS.fetch_add(1, Ordering::SeqCst) == 0 {
            *FIRST.lock().unwrap() = info.to_string();
        }
    }));
}

/// Every document made from `doc` by changing one leaf, emptying one array
/// or dropping one key.
fn mutations(doc: &Value) -> Vec<Value> {
    fn paths(v: &Value, at: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
        out.push(at.clone());
        match v {
            Value::Object(m) => {
                for (k, c) in m {
                    at.push(k.clone());
                    paths(c, at, out);
                    at.pop();
                }
            }
            Value::Array(a) => {
                for (i, c) in a.iter().enumerate().take(8) {
                    at.push(i.to_string());
                    paths(c, at, out);
                    at.pop();
                }
            }
            _ => {}
        }
    }
    fn get<'a>(v: &'a mut Value, path: &[String]) -> &'a mut Value {
        path.iter().fold(v, |v, k| match v {
            Value::Object(m) => m.get_mut(k).unwrap(),
            Value::Array(a) => &mut a[k.parse::<usize>().unwrap()],
            _ => unreachable!(),
        })
    }
    let mut all = Vec::new();
    paths(doc, &mut Vec::new(), &mut all);
    let replacements = [
        json!(-1),
        json!(0),
        json!(1),
        json!(2),
        json!(7),
        json!(4096),
        json!(2147483648u64),
        json!(1e30),
        json!(0.5),
        json!(""),
        json!("X"),
        json!([]),
        json!({}),
        json!(null),
        json!([0, 0, 0, 0]),
    ];
    let mut out = Vec::new();
    for path in all.iter().filter(|p| !p.is_empty()) {
        for r in &replacements {
            let mut d = doc.clone();
            *get(&mut d, path) = r.clone();
            out.push(d);
        }
        // drop the key or element
        let mut d = doc.clone();
        let (last, parent) = path.split_last().unwrap();
        match get(&mut d, parent) {
            Value::Object(m) => {
                m.remove(last);
            }
            Value::Array(a) => {
                a.remove(last.parse::<usize>().unwrap());
            }
            _ => {}
        }
        out.push(d);
    }
    out
}

#[test]
fn mutated_gltf_and_bvh_files_never_panic() {
    install_hook();
    let text = std::fs::read(data::model("glTF2/simple_skin/simple_skin.gltf")).unwrap();
    let doc: Value = serde_json::from_slice(&text).unwrap();
    let docs = mutations(&doc);
    assert!(docs.len() > 2000, "{} mutations", docs.len());
    let (mut ok, mut refused) = (0, 0);
    // writing into the document too (#30, 3): never a panic, and what is
    // written reads back with the animation added
    let skin = gltf::parse(&text, "simple_skin.gltf", None, gltf::AnimationRef::Index(0)).unwrap();
    let bake = gltf_insert::Bake {
        skeleton: &skin.skeleton,
        nodes: &skin.nodes,
        motion: &skin.clip,
        start: 0.0,
        end: 1.0,
        rate: 10.0,
        name: "pw",
    };
    let mut written = 0;
    for d in &docs {
        let bytes = serde_json::to_vec(d).unwrap();
        if let Ok(out) = gltf_insert::insert(&bytes, "mutated.gltf", &bake) {
            written += 1;
            let names = gltf::animation_names(&out, "written.gltf").unwrap();
            assert_eq!(names.last().map(String::as_str), Some("pw"), "{}", String::from_utf8_lossy(&out));
        }
        for anim in [gltf::AnimationRef::Index(0), gltf::AnimationRef::Index(1), gltf::AnimationRef::Name("x")] {
            match gltf::parse(&bytes, "mutated.gltf", None, anim) {
                Ok(_) => ok += 1,
                Err(_) => refused += 1,
            }
        }
        let _ = gltf::animation_names(&bytes, "mutated.gltf");
    }
    // BVH: every token of a small file replaced by an awkward one
    let small = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\nJOINT Leg\n{\nOFFSET 0 -1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -1 0\n}\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.0333\n0 1 0 0 0 0 10 20 30\n0 1 0 0 0 0 10 20 30\n";
    let tokens: Vec<&str> = small.split_whitespace().collect();
    for i in 0..tokens.len() {
        for r in ["", "-1", "1e40", "nan", "{", "}", "99999999999", "JOINT", "End", "MOTION", "7"] {
            let mut t = tokens.clone();
            t[i] = r;
            let _ = bvh::parse(t.join("\n").as_bytes(), "mutated.bvh");
        }
    }
    drop(std::panic::take_hook()); // the default hook again, for the assertions' messages
    let n = PANICS.load(Ordering::SeqCst);
    assert_eq!(n, 0, "{n} panics (each would print to the host's stderr); the first: {}", FIRST.lock().unwrap());
    assert!(ok > 0 && refused > 0, "ok {ok}, refused {refused}");
    assert!(written > 1000, "{written} of {} mutated documents written into", docs.len());
}
