//! A scene large enough to be read on several threads loads exactly as on one: the same
//! objects in the same order, and for a broken copy the same errors.

mod common;

use rayscene::eval::Options;
use rayscene::load::{self, Failure};
use rayscene::scene::Scene;

/// About 1.5 MB: flat spheres, with declares written over several lines, macros and
/// loops among them, so that stretch cuts fall in and around multi-line items.
fn large_scene() -> String {
    let mut text =
        String::from("camera { location <0, 0, -10> look_at 0 }\nlight_source { <10, 10, -10> color rgb 1 }\n");
    text.push_str("#macro Ball(P, R)\n  sphere { P, R pigment { rgb <0.2, 0.4, 0.6> } }\n#end\n");
    for i in 0..16_000 {
        let (x, y, z) = ((i % 40) as f64 * 0.25, (i / 40 % 40) as f64 * 0.25, (i / 1600) as f64 * 0.25);
        text.push_str(&format!(
            "sphere {{ <{x:.2}, {y:.2}, {z:.2}>, 0.1 pigment {{ color rgb <{:.3}, 0.5, 0.5> }} finish {{ phong 0.5 }} }}\n",
            (i % 7) as f64 / 7.0
        ));
        match i % 500 {
            1 => {
                text.push_str(&format!("#declare R{i} = 0.05 +\n  0.01 *\n  {};\nBall(<{x}, {y}, -1>, R{i})\n", i % 3))
            }
            2 => text.push_str(&format!("#for (K, 1, 3)\n  Ball(<{x}, K, -2>, 0.02)\n#end\n")),
            _ => {}
        }
    }
    text
}

fn load_with(text: &str, threads: usize) -> Result<Scene, Failure> {
    let options = Options { threads: Some(threads), ..Options::default() };
    load::load_scene_text("large.scn", text, &options).map(|l| l.value)
}

#[test]
fn a_large_scene_loads_the_same_on_one_thread_and_on_several() {
    let text = large_scene();
    assert!(text.len() > 1_200_000, "{} bytes is too small to be read in parallel", text.len());
    let one = load_with(&text, 1).unwrap_or_else(|f| panic!("{}", common::render_reports(&f.diagnostics, &f.sources)));
    let several = load_with(&text, 3).unwrap();
    assert_eq!(one.object_count(), 16_000 + 32 + 32 * 3);
    assert_eq!(several.object_count(), one.object_count());
    let objects = |s: &Scene| s.objects.clone();
    assert_eq!(objects(&several), objects(&one));
    assert_eq!(several.store.xforms, one.store.xforms);
}

#[test]
fn a_broken_large_scene_reports_the_same_errors_on_one_thread_and_on_several() {
    let text = large_scene()
        .replacen("finish { phong 0.5 }", "finish { phong 0.5 0.5.5 }", 3)
        .replacen("finish { phong 0.5 } }\n", "finish { phong 0.5 } }\n;\n", 2)
        .replace("sphere { <9.75, 9.75, 2.25>", "sphere { , <9.75, 9.75, 2.25>");
    let (Err(one), Err(several)) = (load_with(&text, 1), load_with(&text, 3)) else {
        panic!("the broken scene loads");
    };
    // Three malformed numbers and two stray `;` near the start, a missing centre at the end.
    assert_eq!(one.diagnostics.len(), 6, "{:?}", one.diagnostics);
    assert_eq!(several.diagnostics, one.diagnostics);
}

/// More bounded objects than one block of the acceleration structure holds, from loops
/// over a grid, so that the block built while the scene is read is joined, not rebuilt.
const GRID: &str = "camera { location <-20, 60, -50> look_at <20, 10, 20> }
light_source { <-50, 100, -80> color rgb 1 }
#declare I = 0;
#while (I < 50)
  #declare J = 0;
  #while (J < 20)
    #declare K = 0;
    #while (K < 70)
      sphere { <I, J, K>, 0.45 pigment { rgb <I / 50, J / 20, K / 70> } }
      #declare K = K + 1;
    #end
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
";

fn render_small(scene: Scene) -> Vec<[f32; 3]> {
    use rayscene::render::{RenderOptions, render};
    let opts = RenderOptions { width: 48, height: 36, threads: Some(2), ..RenderOptions::default() };
    render(scene, &opts, &|_| {}).unwrap().0.pixels
}

#[test]
fn blocks_built_while_reading_give_the_image_of_a_tree_built_at_once() {
    let beside =
        load_with(GRID, 2).unwrap_or_else(|f| panic!("{}", common::render_reports(&f.diagnostics, &f.sources)));
    let in_place = load_with(GRID, 1).unwrap();
    assert_eq!(beside.objects.len(), 70_000);
    // One full block of 65536 objects; the last 4464 are left to the tracer.
    assert_eq!(beside.blocks.len(), 1);
    assert_eq!(in_place.blocks.len(), 1);
    let mut at_once = load_with(GRID, 2).unwrap();
    at_once.blocks.clear();
    let image = render_small(beside);
    assert!(image.iter().any(|p| p[0] > 0.3), "the grid is not in view");
    assert_eq!(render_small(in_place), image);
    assert_eq!(render_small(at_once), image);
}
