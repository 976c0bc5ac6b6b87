//! The pages and their assets, compiled into the binary (no CDN, no network).

use axum::http::{header, StatusCode};
use axum::response::{Html, IntoResponse, Response};
use axum::routing::get;
use axum::Router;

/// The pages: one HTML file each, sharing one script and one style sheet.
/// The design page is `/`; `/analyze`, `/tabletop` and `/sweep` the others.
pub fn router() -> Router {
    let mut router = Router::new();
    for (i, p) in PAGE_LIST.iter().enumerate() {
        router = router.route(p.path, get(move || page(&PAGES[i])));
    }
    router
        .route("/assets/app.js", get(|| asset("text/javascript; charset=utf-8", include_str!("assets/app.js"))))
        .route("/assets/app.css", get(|| asset("text/css; charset=utf-8", include_str!("assets/app.css"))))
        .route("/favicon.ico", get(|| asset("image/svg+xml", include_str!("assets/favicon.svg"))))
        // The example survey of the repository, for the analysis page's "load the example".
        .route(
            "/assets/example-survey.csv",
            get(|| asset("text/csv; charset=utf-8", include_str!("../../../examples/survey-tabletop.csv"))),
        )
}

/// One page: its route (also its link in the header), the name the script
/// reads from `data-page`, the title before " · parkjump", and its own markup.
struct Page {
    path: &'static str,
    name: &'static str,
    title: &'static str,
    body: &'static str,
}

/// The pages in the order of the links in the header.
const PAGE_LIST: [Page; 4] = [
    Page { path: "/", name: "design", title: "Design a jump", body: include_str!("assets/design.html") },
    Page { path: "/analyze", name: "analyze", title: "Analyze a survey", body: include_str!("assets/analyze.html") },
    Page { path: "/tabletop", name: "tabletop", title: "Tabletop", body: include_str!("assets/tabletop.html") },
    Page { path: "/sweep", name: "sweep", title: "Sweep", body: include_str!("assets/sweep.html") },
];

/// Where a page takes the shared head and header (`assets/top.html`).
const TOP_MARK: &str = "<!-- top: the shared head and page header (assets/top.html), filled in by pages.rs -->\n";

/// Where a page takes the shared footer (`assets/foot.html`).
const FOOT_MARK: &str = "<!-- foot: the shared footer (assets/foot.html), filled in by pages.rs -->\n";

/// Where a page takes the shared EFH criterion and station spacing inputs.
const CRITERION_FIELDS_MARK: &str =
    "    <!-- criterion-fields: the shared EFH criterion and station spacing inputs, filled in by pages.rs -->\n";

/// Where a page takes the shared rider and air inputs.
const RIDER_FIELDS_MARK: &str =
    "      <!-- rider-fields: the shared \"Rider and air\" inputs, filled in by pages.rs -->\n";

/// The four pages put together on first use from their own markup and the
/// pieces they share, each written once: the head and header
/// (`assets/top.html`, with the page's title, its `data-page` and its own
/// link marked "here"), the footer (`assets/foot.html`), the criterion and
/// station inputs (`assets/criterion-fields.html`) and the "Rider and air"
/// inputs (`assets/rider-fields.html`).
static PAGES: std::sync::LazyLock<[String; 4]> = std::sync::LazyLock::new(|| PAGE_LIST.each_ref().map(assemble));

fn assemble(p: &Page) -> String {
    let link = format!("<a href=\"{}\" >", p.path);
    let top = include_str!("assets/top.html")
        .replacen("{{title}}", p.title, 1)
        .replacen("{{page}}", p.name, 1)
        .replacen(&link, &format!("<a href=\"{}\" class=\"here\">", p.path), 1);
    p.body
        .replacen(TOP_MARK, &top, 1)
        .replacen(FOOT_MARK, include_str!("assets/foot.html"), 1)
        .replacen(CRITERION_FIELDS_MARK, include_str!("assets/criterion-fields.html"), 1)
        .replacen(RIDER_FIELDS_MARK, include_str!("assets/rider-fields.html"), 1)
}

async fn page(html: &'static str) -> Response {
    // The pages may talk only to this server: the policy makes a stray
    // external fetch fail loudly in the browser instead of leaking.
    (
        [(
            header::CONTENT_SECURITY_POLICY,
            "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; connect-src 'self'",
        )],
        Html(html),
    )
        .into_response()
}

async fn asset(content_type: &'static str, body: &'static str) -> Response {
    ([(header::CONTENT_TYPE, content_type), (header::CACHE_CONTROL, "no-cache")], body).into_response()
}

/// A plain 404 page.
pub fn not_found() -> Response {
    (
        StatusCode::NOT_FOUND,
        Html("<!doctype html><title>Not found</title><p>Not found. <a href=\"/\">Design a jump</a>.</p>"),
    )
        .into_response()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_page_has_the_shared_rider_inputs_once() {
        for html in PAGES.iter() {
            assert!(!html.contains("rider-fields"), "a page still holds the mark");
            assert_eq!(html.matches(r#"name="mass_kg""#).count(), 1);
            assert_eq!(html.matches(r#"name="no_drag""#).count(), 1);
        }
    }

    #[test]
    fn every_page_has_its_own_title_name_and_link_marked_here() {
        for (p, html) in PAGE_LIST.iter().zip(PAGES.iter()) {
            assert!(html.starts_with("<!doctype html>\n") && html.ends_with("</html>\n"), "{}", p.name);
            let title = format!("<title>{} · parkjump</title>", p.title);
            assert_eq!(html.matches(&title).count(), 1, "{}", p.name);
            assert_eq!(html.matches("<title>").count(), 1, "{}", p.name);
            assert_eq!(html.matches(&format!("<body data-page=\"{}\">", p.name)).count(), 1, "{}", p.name);
            assert_eq!(html.matches("data-page=").count(), 1, "{}", p.name);
            assert_eq!(html.matches(r#"class="here""#).count(), 1, "{}", p.name);
            assert!(html.contains(&format!("<a href=\"{}\" class=\"here\">", p.path)), "{}", p.name);
            for other in PAGE_LIST.iter() {
                assert!(
                    html.contains(&format!("<a href=\"{}\" ", other.path)),
                    "{}: no link to {}",
                    p.name,
                    other.path
                );
            }
            assert_eq!(html.matches(r#"<footer "#).count(), 1, "{}", p.name);
            assert!(!html.contains("{{") && !html.contains("}}"), "{}: a placeholder is left", p.name);
            assert!(!html.contains("<!--"), "{}: a mark is left", p.name);
        }
        let mut titles: Vec<_> = PAGE_LIST.iter().map(|p| p.title).collect();
        titles.sort_unstable();
        titles.dedup();
        assert_eq!(titles.len(), PAGE_LIST.len(), "two pages share a title");
    }

    #[test]
    fn the_criterion_and_station_inputs_stand_once_where_they_are_shared() {
        for (p, html) in PAGE_LIST.iter().zip(PAGES.iter()) {
            let spacing = html.matches(r#"name="spacing_m""#).count();
            assert_eq!(spacing, usize::from(matches!(p.name, "analyze" | "tabletop")), "{}", p.name);
            assert!(html.matches(r#"name="criterion_m""#).count() <= 1, "{}", p.name);
        }
    }
}
