//! The report's replay section: a link to each task's 3-D page and its strip of frames (the
//! paper's Fig. 16 counterpart).

use std::fmt::Write as _;

use super::inputs::ReplayLink;

/// The section, empty when there are no replays.
pub fn replay_section(replays: &[ReplayLink]) -> String {
    if replays.is_empty() {
        return String::new();
    }
    let mut out = String::from(
        "## Replays in 3-D\n\nEach page plays the first evaluation episode of the task in any current browser, offline \
         (one self-contained file). Space plays and pauses, the arrows step, `#t=SECONDS` after the file name opens it \
         paused at that time.\n\n",
    );
    for r in replays {
        let _ = writeln!(out, "- `{}`: [{}]({})", r.task.name(), r.controllers.join(" against "), r.page);
    }
    out.push('\n');
    for r in replays {
        if let Some((png, times)) = &r.strip {
            let t: Vec<String> = times.iter().map(|t| format!("{t:.1} s")).collect();
            let _ = writeln!(
                out,
                "![Fig. 16 counterpart, {}: {} at {}]({png})\n\n*Fig. 16 counterpart, `{}`*: {} at t = {}, left to \
                 right, drawn from the replay's scene.\n",
                r.task.name(),
                r.controllers[0],
                t.join(", "),
                r.task.name(),
                r.controllers[0],
                t.join(", ")
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::Task;

    #[test]
    fn section_links_page_and_strip() {
        let r = ReplayLink {
            task: Task::AvoidPit,
            controllers: vec!["sac".into(), "tripod".into()],
            page: "replay/avoid-pit.html".into(),
            strip: Some(("fig16_strip_avoid-pit.png".into(), vec![0.0, 2.5])),
        };
        let s = replay_section(&[r]);
        assert!(s.contains("[sac against tripod](replay/avoid-pit.html)"), "{s}");
        assert!(s.contains("](fig16_strip_avoid-pit.png)") && s.contains("t = 0.0 s, 2.5 s"), "{s}");
        assert!(replay_section(&[]).is_empty());
    }
}
