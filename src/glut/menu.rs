//! GLUT pop-up menus: the menus themselves (`glutCreateMenu`, `glutAddMenuEntry`...), and,
//! in a real window, the open menu: its geometry, the item under the pointer, and its
//! picture drawn over the window's last frame (8x8 glyphs). Scripts choose entries
//! directly (`menu right 2`), without the pictures.

/// One menu item.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Item {
    /// Its label.
    pub label: String,
    /// What choosing it does.
    pub kind: ItemKind,
}

/// An entry (calls the menu's callback with its value) or a submenu.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ItemKind {
    /// `glutAddMenuEntry` value.
    Entry(i32),
    /// `glutAddSubMenu` menu id.
    Sub(i32),
}

/// A menu (its callback lives with the C layer, by id).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Menu {
    /// Items, in order (GLUT numbers them from 1).
    pub items: Vec<Item>,
}

/// Item height in pixels.
pub const ITEM_HEIGHT: i32 = 18;
/// Space left and right of a label.
const PAD: i32 = 8;
/// Room for the submenu arrow.
const ARROW: i32 = 12;

/// One level of an open menu (the menu, and submenus opened from it).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Level {
    /// Menu id.
    pub menu: i32,
    /// Top-left corner in window pixels.
    pub x: i32,
    /// Top-left corner in window pixels.
    pub y: i32,
    /// Width in pixels.
    pub width: i32,
    /// Number of items.
    pub items: usize,
    /// The item under the pointer.
    pub highlight: Option<usize>,
}

impl Level {
    fn height(&self) -> i32 {
        self.items as i32 * ITEM_HEIGHT
    }

    fn item_at(&self, px: i32, py: i32) -> Option<usize> {
        if px < self.x || px >= self.x + self.width || py < self.y || py >= self.y + self.height() {
            return None;
        }
        Some(((py - self.y) / ITEM_HEIGHT) as usize)
    }
}

/// A menu open in a window.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OpenMenu {
    /// The window.
    pub window: i32,
    /// The button that opened it.
    pub button: i32,
    /// Where it was opened (for the menu status callback).
    pub origin: (i32, i32),
    /// The root menu and the submenus open from it, in order.
    pub levels: Vec<Level>,
    /// The pointer moved (or a button was pressed) since it opened: a release then
    /// closes it even away from an entry.
    pub moved: bool,
}

/// What a pointer event did to an open menu.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MenuOutcome {
    /// Still open (the picture may have changed).
    Open,
    /// Closed without a choice.
    Closed,
    /// Closed: entry `value` of menu `menu` was chosen.
    Chosen {
        /// Menu id.
        menu: i32,
        /// The entry's value.
        value: i32,
    },
}

/// The width in pixels of `menu` drawn open: its longest label in 8-pixel glyphs, padding,
/// and room for an arrow if it has submenus. (Items are [`ITEM_HEIGHT`] high; a submenu
/// opens at the right edge, level with its item.)
pub fn width(menu: &Menu) -> i32 {
    let chars = menu
        .items
        .iter()
        .map(|i| i.label.chars().count())
        .max()
        .unwrap_or(0) as i32;
    let arrow = if menu
        .items
        .iter()
        .any(|i| matches!(i.kind, ItemKind::Sub(_)))
    {
        ARROW
    } else {
        0
    };
    (2 * PAD + 8 * chars + arrow).max(40)
}

fn level_for(menus: &impl Fn(i32) -> Option<Menu>, id: i32, x: i32, y: i32) -> Option<Level> {
    let m = menus(id)?;
    Some(Level {
        menu: id,
        x,
        y,
        width: width(&m),
        items: m.items.len(),
        highlight: None,
    })
}

impl OpenMenu {
    /// Opens menu `id` with its top-left corner at the pointer, moved in to fit the window
    /// where it can. `menus` looks menus up by id.
    pub fn open(
        menus: &impl Fn(i32) -> Option<Menu>,
        window: i32,
        button: i32,
        id: i32,
        pointer: (i32, i32),
        window_size: (i32, i32),
    ) -> Option<OpenMenu> {
        let mut l = level_for(menus, id, pointer.0, pointer.1)?;
        l.x = l.x.min(window_size.0 - l.width).max(0);
        l.y = l.y.min(window_size.1 - l.height()).max(0);
        Some(OpenMenu {
            window,
            button,
            origin: pointer,
            levels: vec![l],
            moved: false,
        })
    }

    /// The pointer is at (px, py): highlights the item under it, opening or closing submenus.
    pub fn hover(&mut self, menus: &impl Fn(i32) -> Option<Menu>, px: i32, py: i32) {
        // The deepest level under the pointer keeps its submenus up to itself.
        let Some(depth) = (0..self.levels.len())
            .rev()
            .find(|&d| self.levels[d].item_at(px, py).is_some())
        else {
            // Away from every level: keep the open chain, clear the deepest highlight.
            if let Some(l) = self.levels.last_mut() {
                l.highlight = None;
            }
            return;
        };
        self.levels.truncate(depth + 1);
        let l = &mut self.levels[depth];
        let item = l.item_at(px, py);
        l.highlight = item;
        let (menu, lx, lw, ly) = (l.menu, l.x, l.width, l.y);
        if let (Some(i), Some(m)) = (item, menus(menu))
            && let Some(ItemKind::Sub(sub)) = m.items.get(i).map(|it| it.kind)
            && let Some(child) = level_for(menus, sub, lx + lw, ly + i as i32 * ITEM_HEIGHT)
        {
            self.levels.push(child);
        }
    }

    /// A button went up at (px, py).
    pub fn release(
        &mut self,
        menus: &impl Fn(i32) -> Option<Menu>,
        px: i32,
        py: i32,
    ) -> MenuOutcome {
        self.hover(menus, px, py);
        let hit = self
            .levels
            .iter()
            .rev()
            .find_map(|l| Some((l.menu, l.item_at(px, py)?)));
        match hit {
            Some((menu, i)) => match menus(menu).and_then(|m| m.items.get(i).map(|it| it.kind)) {
                Some(ItemKind::Entry(value)) => MenuOutcome::Chosen { menu, value },
                // A submenu's own item: the submenu stays open.
                Some(ItemKind::Sub(_)) => MenuOutcome::Open,
                None => MenuOutcome::Closed,
            },
            None if !self.moved => {
                // Press and release where it opened: it stays open for a second click.
                self.moved = true;
                MenuOutcome::Open
            }
            None => MenuOutcome::Closed,
        }
    }

    /// Draws the open menu over `pixels` (`width` x `height`, 0x00RRGGBB, top row first).
    pub fn draw(
        &self,
        menus: &impl Fn(i32) -> Option<Menu>,
        pixels: &mut [u32],
        width: i32,
        height: i32,
    ) {
        const FACE: u32 = 0x00d4_d0c8;
        const EDGE: u32 = 0x0040_4040;
        const TEXT: u32 = 0x0000_0000;
        const HI_FACE: u32 = 0x0030_4890;
        const HI_TEXT: u32 = 0x00ff_ffff;
        let mut fill = |x0: i32, y0: i32, w: i32, h: i32, c: u32| {
            for y in y0.max(0)..(y0 + h).min(height) {
                for x in x0.max(0)..(x0 + w).min(width) {
                    pixels[(y * width + x) as usize] = c;
                }
            }
        };
        for l in &self.levels {
            let Some(m) = menus(l.menu) else { continue };
            fill(l.x, l.y, l.width, l.height(), EDGE);
            for (i, item) in m.items.iter().enumerate() {
                let hi = l.highlight == Some(i);
                let y = l.y + i as i32 * ITEM_HEIGHT;
                fill(
                    l.x + 1,
                    y + 1,
                    l.width - 2,
                    ITEM_HEIGHT - 1,
                    if hi { HI_FACE } else { FACE },
                );
                let color = if hi { HI_TEXT } else { TEXT };
                let mut tx = l.x + PAD;
                let ty = y + (ITEM_HEIGHT - 8) / 2;
                let mut text: Vec<char> = item.label.chars().collect();
                if matches!(item.kind, ItemKind::Sub(_)) {
                    // The arrow at the right edge.
                    glyph(&mut fill, l.x + l.width - PAD - 6, ty, '>', color);
                }
                for c in text.drain(..) {
                    glyph(&mut fill, tx, ty, c, color);
                    tx += 8;
                }
            }
        }
    }
}

/// One 8x8 glyph (non-ASCII characters draw as a box).
fn glyph(fill: &mut impl FnMut(i32, i32, i32, i32, u32), x: i32, y: i32, c: char, color: u32) {
    let rows = if (c as u32) < 128 {
        font8x8::legacy::BASIC_LEGACY[c as usize]
    } else {
        [0x7e, 0x42, 0x42, 0x42, 0x42, 0x42, 0x7e, 0x00]
    };
    for (dy, bits) in rows.iter().enumerate() {
        for dx in 0..8 {
            if bits & (1 << dx) != 0 {
                fill(x + dx, y + dy as i32, 1, 1, color);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn menus(id: i32) -> Option<Menu> {
        let e = |l: &str, v| Item {
            label: l.into(),
            kind: ItemKind::Entry(v),
        };
        match id {
            1 => Some(Menu {
                items: vec![
                    e("Red", 10),
                    Item {
                        label: "Shapes".into(),
                        kind: ItemKind::Sub(2),
                    },
                    e("Quit", 99),
                ],
            }),
            2 => Some(Menu {
                items: vec![e("Cube", 20), e("Sphere", 21)],
            }),
            _ => None,
        }
    }

    #[test]
    fn hover_opens_submenus_and_release_chooses() {
        let mut m = OpenMenu::open(&menus, 1, 2, 1, (10, 10), (400, 400)).unwrap();
        let l0 = m.levels[0].clone();
        // Over the second item ("Shapes"): its submenu opens to the right.
        let (x, y) = (l0.x + 5, l0.y + ITEM_HEIGHT + 5);
        m.hover(&menus, x, y);
        assert_eq!(m.levels.len(), 2);
        assert_eq!(m.levels[0].highlight, Some(1));
        let sub = m.levels[1].clone();
        assert_eq!((sub.x, sub.y), (l0.x + l0.width, l0.y + ITEM_HEIGHT));
        // Release over "Sphere".
        let got = m.release(&menus, sub.x + 3, sub.y + ITEM_HEIGHT + 3);
        assert_eq!(got, MenuOutcome::Chosen { menu: 2, value: 21 });
    }

    #[test]
    fn a_click_in_place_keeps_it_open_then_a_release_outside_closes() {
        let mut m = OpenMenu::open(&menus, 1, 2, 1, (390, 390), (400, 400)).unwrap();
        // Moved in to fit the window.
        assert!(m.levels[0].x + m.levels[0].width <= 400);
        assert!(m.levels[0].y + 3 * ITEM_HEIGHT <= 400);
        assert_eq!(m.release(&menus, 0, 0), MenuOutcome::Open);
        assert_eq!(m.release(&menus, 0, 0), MenuOutcome::Closed);
    }

    #[test]
    fn the_picture_shows_items_and_the_highlight() {
        let mut m = OpenMenu::open(&menus, 1, 2, 1, (0, 0), (200, 100)).unwrap();
        m.hover(&menus, 2, 2);
        let mut px = vec![0x123456u32; 200 * 100];
        m.draw(&menus, &mut px, 200, 100);
        let w = m.levels[0].width as usize;
        // Highlighted first item, plain third item, untouched pixels beyond the menu.
        assert!(px[(ITEM_HEIGHT as usize / 2) * 200..][..w].contains(&0x00ff_ffff));
        assert!(px[(ITEM_HEIGHT as usize * 5 / 2) * 200..][..w].contains(&0));
        assert_eq!(px[90 * 200 + 199], 0x123456);
    }
}
