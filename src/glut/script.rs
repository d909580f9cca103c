//! `SOFTGL_EVENTS`: scripted input. Steps are separated by `;` (or newlines), run in order
//! after the first frame is shown; after each step GLUT draws the pending redisplays.
//!
//! | step | what GLUT does |
//! |---|---|
//! | `key C` | keyboard then keyboard-up with character C (`space`, `esc`, `enter`, `tab`, `backspace`, `delete` name those) |
//! | `special NAME` | special then special-up: `F1`..`F12`, `LEFT`, `UP`, `RIGHT`, `DOWN`, `PAGE_UP`, `PAGE_DOWN`, `HOME`, `END`, `INSERT` |
//! | `press B X Y`, `release B X Y`, `click B X Y` | mouse button B (`left`, `middle`, `right`) at (X, Y); the pointer moves there first if it is elsewhere (motion / passive motion) |
//! | `move X Y` | pointer to (X, Y): motion while a button is held, passive motion otherwise (outside the window: only in a drag) |
//! | `wheel up\|down X Y` | one wheel click at (X, Y) (the wheel callback, or buttons 3/4 as freeglut) |
//! | `menu B ENTRY` | chooses item ENTRY (from 1; `2.1` for item 1 of the submenu at item 2) of the menu attached to button B |
//! | `reshape W H` | the window is resized to W x H |
//! | `idle N` | N idle callbacks, each followed by the pending redisplays |
//! | `wait MS` | the clock advances by MS milliseconds; timers due fire in order |
//! | `capture PATH` | writes the current frame (`.png` or `.ppm`) |
//! | `window N` | later steps go to window N (by default: the first window still open) |
//! | `quit` | the window manager's close of the window |
//!
//! Modifiers prefix the key or button: `key shift+a` (delivers `A`), `key ctrl+c`,
//! `click ctrl+left 10 20`, `special alt+F4`. As freeglut 3 on X11 does, each modifier key is
//! itself reported as a special key (`GLUT_KEY_SHIFT_L`, `_CTRL_L`, `_ALT_L`) pressed before
//! and released after.

use std::path::PathBuf;

use super::event::{self, Key, special};

/// One script step.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// A key pressed and released, with modifiers.
    Key {
        /// The key (character already shifted / controlled as X would deliver it).
        key: Key,
        /// `ACTIVE_*` bits.
        modifiers: i32,
    },
    /// A mouse button action.
    Button {
        /// GLUT button number.
        button: i32,
        /// Press, release or both.
        kind: ButtonAction,
        /// Where.
        x: i32,
        /// Where.
        y: i32,
        /// `ACTIVE_*` bits.
        modifiers: i32,
    },
    /// The wheel turned one click up (true) or down.
    Wheel {
        /// Up (away from the user).
        up: bool,
        /// Where.
        x: i32,
        /// Where.
        y: i32,
        /// `ACTIVE_*` bits.
        modifiers: i32,
    },
    /// The pointer moves.
    Move {
        /// To x.
        x: i32,
        /// To y.
        y: i32,
    },
    /// A menu entry is chosen.
    Menu {
        /// The button the menu is attached to.
        button: i32,
        /// Item numbers from 1: the item, then items of submenus.
        path: Vec<usize>,
    },
    /// The window is resized.
    Reshape {
        /// Width.
        width: i32,
        /// Height.
        height: i32,
    },
    /// Idle callbacks.
    Idle(u32),
    /// The clock advances (milliseconds).
    Wait(u64),
    /// Writes the current frame.
    Capture(PathBuf),
    /// Later steps go to window N (`glutCreateWindow`'s id).
    Window(i32),
    /// The window is closed.
    Quit,
}

/// Press, release, or click (both).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ButtonAction {
    /// Down only.
    Press,
    /// Up only.
    Release,
    /// Down then up.
    Click,
}

/// A step with its number (from 1) and text, for messages.
#[derive(Clone, Debug, PartialEq)]
pub struct Numbered {
    /// Step number, from 1.
    pub number: usize,
    /// The step as written.
    pub text: String,
    /// The step.
    pub step: Step,
}

impl Numbered {
    /// An error message about this step.
    pub fn error(&self, msg: &str) -> String {
        format!(
            "SOFTGL_EVENTS step {} ('{}'): {msg}",
            self.number, self.text
        )
    }
}

/// Parses a script. The error names the step (number from 1, and its text).
pub fn parse(text: &str) -> Result<Vec<Step>, String> {
    Ok(parse_numbered(text)?.into_iter().map(|n| n.step).collect())
}

/// [`parse`], keeping each step's number and text.
pub fn parse_numbered(text: &str) -> Result<Vec<Numbered>, String> {
    text.split([';', '\n'])
        .map(str::trim)
        .filter(|s| !s.is_empty() && !s.starts_with('#'))
        .enumerate()
        .map(|(i, s)| {
            let n = Numbered {
                number: i + 1,
                text: s.to_string(),
                step: Step::Quit,
            };
            match parse_step(s) {
                Ok(step) => Ok(Numbered { step, ..n }),
                Err(e) => Err(n.error(&e)),
            }
        })
        .collect()
}

fn parse_step(s: &str) -> Result<Step, String> {
    let words: Vec<&str> = s.split_whitespace().collect();
    let (verb, args) = words.split_first().ok_or("empty step")?;
    let want = |n: usize, usage: &str| -> Result<(), String> {
        if args.len() == n {
            Ok(())
        } else {
            Err(format!("expected '{usage}'"))
        }
    };
    let verb = verb.to_ascii_lowercase();
    match verb.as_str() {
        "key" => {
            want(1, "key C")?;
            let (modifiers, name) = split_modifiers(args[0])?;
            Ok(Step::Key {
                key: Key::Char(key_char(name, modifiers)?),
                modifiers,
            })
        }
        "special" => {
            want(1, "special NAME")?;
            let (modifiers, name) = split_modifiers(args[0])?;
            Ok(Step::Key {
                key: Key::Special(special_code(name)?),
                modifiers,
            })
        }
        "press" | "release" | "click" => {
            want(3, &format!("{verb} BUTTON X Y"))?;
            let (modifiers, name) = split_modifiers(args[0])?;
            let kind = match verb.as_str() {
                "press" => ButtonAction::Press,
                "release" => ButtonAction::Release,
                _ => ButtonAction::Click,
            };
            Ok(Step::Button {
                button: button(name)?,
                kind,
                x: coord(args[1])?,
                y: coord(args[2])?,
                modifiers,
            })
        }
        "wheel" => {
            want(3, "wheel up|down X Y")?;
            let (modifiers, dir) = split_modifiers(args[0])?;
            let up = match dir.to_ascii_lowercase().as_str() {
                "up" => true,
                "down" => false,
                _ => return Err(format!("wheel direction must be up or down, not '{dir}'")),
            };
            Ok(Step::Wheel {
                up,
                x: coord(args[1])?,
                y: coord(args[2])?,
                modifiers,
            })
        }
        "move" => {
            want(2, "move X Y")?;
            Ok(Step::Move {
                x: coord(args[0])?,
                y: coord(args[1])?,
            })
        }
        "menu" => {
            want(2, "menu BUTTON ENTRY")?;
            let path = args[1]
                .split('.')
                .map(|p| match p.parse::<usize>() {
                    Ok(n) if n >= 1 => Ok(n),
                    _ => Err(format!("menu entries are numbered from 1, not '{p}'")),
                })
                .collect::<Result<Vec<_>, _>>()?;
            Ok(Step::Menu {
                button: button(args[0])?,
                path,
            })
        }
        "reshape" => {
            want(2, "reshape W H")?;
            let size = |a: &str| match a.parse::<i32>() {
                Ok(n) if n >= 1 => Ok(n),
                _ => Err(format!("window sizes are whole numbers from 1, not '{a}'")),
            };
            Ok(Step::Reshape {
                width: size(args[0])?,
                height: size(args[1])?,
            })
        }
        "idle" => {
            want(1, "idle N")?;
            let n = args[0]
                .parse::<u32>()
                .map_err(|_| format!("idle count must be a whole number, not '{}'", args[0]))?;
            Ok(Step::Idle(n))
        }
        "wait" => {
            want(1, "wait MS")?;
            let ms = args[0]
                .parse::<u64>()
                .map_err(|_| format!("wait time must be whole milliseconds, not '{}'", args[0]))?;
            Ok(Step::Wait(ms))
        }
        "capture" => {
            // The path is the rest of the step (it may hold spaces).
            let path = s[s.find(char::is_whitespace).unwrap_or(s.len())..].trim();
            if path.is_empty() {
                return Err("expected 'capture PATH'".into());
            }
            Ok(Step::Capture(PathBuf::from(path)))
        }
        "window" => {
            want(1, "window N")?;
            match args[0].parse::<i32>() {
                Ok(n) if n >= 1 => Ok(Step::Window(n)),
                _ => Err(format!(
                    "window ids are whole numbers from 1, not '{}'",
                    args[0]
                )),
            }
        }
        "quit" => {
            want(0, "quit")?;
            Ok(Step::Quit)
        }
        _ => Err(format!(
            "unknown step '{verb}' (steps: key, special, press, release, click, move, wheel, \
             menu, reshape, idle, wait, capture, window, quit)"
        )),
    }
}

/// `shift+ctrl+a` → (SHIFT | CTRL, "a"). A lone `+` (or a final `++`) is the key `+`.
fn split_modifiers(s: &str) -> Result<(i32, &str), String> {
    let mut mods = 0;
    let mut rest = s;
    while let Some(k) = rest.find('+') {
        if k == 0 {
            break; // the key "+" itself
        }
        let m = match rest[..k].to_ascii_lowercase().as_str() {
            "shift" => event::ACTIVE_SHIFT,
            "ctrl" | "control" => event::ACTIVE_CTRL,
            "alt" => event::ACTIVE_ALT,
            other => return Err(format!("unknown modifier '{other}' (shift, ctrl, alt)")),
        };
        mods |= m;
        rest = &rest[k + 1..];
    }
    if rest.is_empty() {
        return Err(format!("'{s}' names no key or button after its modifiers"));
    }
    Ok((mods, rest))
}

/// The character X delivers for key `name` with `mods` held.
fn key_char(name: &str, mods: i32) -> Result<u8, String> {
    let c = match name.to_ascii_lowercase().as_str() {
        "space" => b' ',
        "esc" | "escape" => 27,
        "enter" | "return" => 13,
        "tab" => 9,
        "backspace" => 8,
        "delete" | "del" => 127,
        _ => {
            let b = name.as_bytes();
            if b.len() != 1 || !(0x21..0x7f).contains(&b[0]) {
                return Err(format!(
                    "'{name}' is not one printable character nor space, esc, enter, tab, \
                     backspace, delete"
                ));
            }
            b[0]
        }
    };
    let mut c = c;
    if mods & event::ACTIVE_SHIFT != 0 && c.is_ascii_lowercase() {
        c = c.to_ascii_uppercase();
    }
    if mods & event::ACTIVE_CTRL != 0 && c.is_ascii_alphabetic() {
        c &= 0x1f;
    }
    Ok(c)
}

fn special_code(name: &str) -> Result<i32, String> {
    let n = name.to_ascii_uppercase();
    if let Some(k) = n.strip_prefix('F')
        && let Ok(k) = k.parse::<i32>()
        && (1..=12).contains(&k)
    {
        return Ok(special::F1 + k - 1);
    }
    Ok(match n.as_str() {
        "LEFT" => special::LEFT,
        "UP" => special::UP,
        "RIGHT" => special::RIGHT,
        "DOWN" => special::DOWN,
        "PAGE_UP" => special::PAGE_UP,
        "PAGE_DOWN" => special::PAGE_DOWN,
        "HOME" => special::HOME,
        "END" => special::END,
        "INSERT" => special::INSERT,
        _ => {
            return Err(format!(
                "unknown special key '{name}' (F1..F12, LEFT, UP, RIGHT, DOWN, PAGE_UP, \
                 PAGE_DOWN, HOME, END, INSERT)"
            ));
        }
    })
}

fn button(name: &str) -> Result<i32, String> {
    match name.to_ascii_lowercase().as_str() {
        "left" => Ok(event::LEFT_BUTTON),
        "middle" => Ok(event::MIDDLE_BUTTON),
        "right" => Ok(event::RIGHT_BUTTON),
        _ => Err(format!("unknown button '{name}' (left, middle, right)")),
    }
}

fn coord(s: &str) -> Result<i32, String> {
    s.parse::<i32>()
        .map_err(|_| format!("'{s}' is not a whole-number coordinate"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_step_kind_parses() {
        let s = parse(
            "key a; key shift+a; key ctrl+c; key space; key esc; key +; key shift++;\
             special F12; special alt+LEFT; press left 1 2; release right 3 4;\
             click ctrl+middle 5 6; move 7 8; wheel down 1 1; menu right 2.1; reshape 640 480;\
             idle 3; wait 250; capture out dir/x.png; quit",
        )
        .unwrap();
        use Step::*;
        assert_eq!(
            s[..7],
            [
                Key {
                    key: super::Key::Char(b'a'),
                    modifiers: 0
                },
                Key {
                    key: super::Key::Char(b'A'),
                    modifiers: event::ACTIVE_SHIFT
                },
                Key {
                    key: super::Key::Char(3),
                    modifiers: event::ACTIVE_CTRL
                },
                Key {
                    key: super::Key::Char(b' '),
                    modifiers: 0
                },
                Key {
                    key: super::Key::Char(27),
                    modifiers: 0
                },
                Key {
                    key: super::Key::Char(b'+'),
                    modifiers: 0
                },
                Key {
                    key: super::Key::Char(b'+'),
                    modifiers: event::ACTIVE_SHIFT
                },
            ]
        );
        assert_eq!(
            s[8],
            Key {
                key: super::Key::Special(special::LEFT),
                modifiers: event::ACTIVE_ALT
            }
        );
        assert_eq!(
            s[11],
            Button {
                button: 1,
                kind: ButtonAction::Click,
                x: 5,
                y: 6,
                modifiers: event::ACTIVE_CTRL
            }
        );
        assert_eq!(
            s[14],
            Menu {
                button: 2,
                path: vec![2, 1]
            }
        );
        assert_eq!(s[17], Wait(250));
        assert_eq!(s[18], Capture("out dir/x.png".into()));
        assert_eq!(s[19], Quit);
        assert_eq!(s.len(), 20);
    }

    #[test]
    fn errors_name_the_step() {
        for (script, needle) in [
            ("key a; kye b", "step 2 ('kye b'): unknown step 'kye'"),
            ("key", "step 1 ('key'): expected 'key C'"),
            ("key ab", "not one printable character"),
            ("special F13", "unknown special key 'F13'"),
            ("click left 1", "expected 'click BUTTON X Y'"),
            ("click lft 1 2", "unknown button 'lft'"),
            ("move 1 x", "'x' is not a whole-number coordinate"),
            ("menu right 0", "numbered from 1"),
            ("reshape 0 10", "from 1"),
            ("wait -5", "whole milliseconds"),
            ("key hyper+a", "unknown modifier 'hyper'"),
            ("capture", "expected 'capture PATH'"),
            ("quit now", "expected 'quit'"),
        ] {
            let e = parse(script).unwrap_err();
            assert!(e.contains(needle), "{script}: {e}");
        }
    }
}
