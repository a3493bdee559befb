//! Safe results: every file of a run lands whole, and the folder says whether the set is.
//!
//! Each file is written to a temporary name in its own folder and renamed into place (a
//! rename within one file system is atomic on POSIX), so a reader never sees a half-written
//! file under its real name. `manifest.json` is written last, the same way: it lists every
//! file of the run with its size and SHA-256 and the provenance (scenario, its SHA-256,
//! version, seed, command line). A folder without a manifest, or whose files do not match
//! it, holds no complete result set.
//!
//! Rerun rule: a run into a folder that holds an earlier result set first removes that set's
//! files (by its manifest, or by the journal `.squeal-journal` a killed run leaves behind:
//! the names it had begun to write, one a line). A folder holding anything else is refused
//! unless `--force`, so that a typo in `--out` cannot mix results with unrelated files and an
//! old run's figures never sit beside a new run's numbers.

use crate::finite;
use anyhow::{Context, Result, bail};
use serde::Serialize;
use serde_json::{Value, json};
use squeal_loop::sha256_hex;
use std::io::Write as _;
use std::path::{Component, Path, PathBuf};

/// The manifest's schema name.
pub const MANIFEST_SCHEMA: &str = "squeal-manifest/1";
/// Name of the journal of files begun by a run that has not finished.
const JOURNAL: &str = ".squeal-journal";

/// One file of a result set, as the manifest lists it.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct FileEntry {
    /// Path relative to the result set's folder, `/`-separated.
    pub path: String,
    /// Size, bytes.
    pub bytes: u64,
    /// Lower-case hex SHA-256 of the content.
    pub sha256: String,
}

/// The files of one run, written safely, with their manifest.
pub struct ResultSet {
    dir: PathBuf,
    manifest_name: String,
    provenance: Value,
    files: Vec<FileEntry>,
    /// The journal this set's files are entered in: its own, or for a [`nested`](Self::nested)
    /// set the outermost set's, with `journal_prefix` (the set's folder there, `a/b/`) before
    /// each name.
    journal_path: PathBuf,
    journal_prefix: String,
}

impl ResultSet {
    /// A result set that owns the folder `dir` (created if needed). `provenance` is the JSON
    /// object of what every result file records (see `Source::record`).
    pub fn folder(dir: &Path, force: bool, provenance: Value) -> Result<Self> {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let set = Self::new(dir, "manifest.json", provenance);
        set.remove_previous()?;
        if !force && let Some(other) = first_entry(dir)? {
            bail!(
                "--out {}: the folder is not empty and holds no squeal result set (no manifest.json; \
                 found {}); choose an empty folder or pass --force to write into it",
                dir.display(),
                other
            );
        }
        Ok(set)
    }

    /// A result set of named files inside a folder it does not own (e.g. `wheel-fe --out
    /// wheel.json` and the figures beside it): its manifest is `<stem>.manifest.json`, and a
    /// file it would overwrite that no earlier manifest of the same name lists is refused
    /// unless `force`.
    pub fn beside(main_file: &Path, force: bool, provenance: Value) -> Result<Self> {
        let dir = match main_file.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let stem = main_file
            .file_stem()
            .and_then(|s| s.to_str())
            .with_context(|| format!("--out {}: not a file name", main_file.display()))?;
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let set = Self::new(&dir, &format!("{stem}.manifest.json"), provenance);
        set.remove_previous()?;
        if !force && main_file.exists() {
            bail!(
                "--out {}: the file exists and is not listed in {}; remove it or pass --force to overwrite it",
                main_file.display(),
                set.manifest_name
            );
        }
        Ok(set)
    }

    fn new(dir: &Path, manifest_name: &str, provenance: Value) -> Self {
        Self {
            dir: dir.to_path_buf(),
            manifest_name: manifest_name.to_owned(),
            provenance,
            files: Vec::new(),
            journal_path: dir.join(journal_name(manifest_name)),
            journal_prefix: String::new(),
        }
    }

    /// A result set of its own (its `manifest.json`, listing its files relative to it) in
    /// the folder `rel` of this one, e.g. one variant of a study in `variants/<name>`. Its
    /// files are entered in this set's journal, so that a killed run's leftovers are removed
    /// by the next run into this set's folder; [`finish_into`](Self::finish_into) lists them
    /// (its manifest included) in this set's manifest. `rel` must hold nothing yet (this
    /// set's folder was emptied of earlier results when it was opened).
    pub fn nested(&self, rel: &str, provenance: Value) -> Result<Self> {
        let dir = self.path_of(rel)?;
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        Ok(Self {
            dir,
            manifest_name: "manifest.json".to_owned(),
            provenance,
            files: Vec::new(),
            journal_path: self.journal_path.clone(),
            journal_prefix: format!("{}{}/", self.journal_prefix, rel.trim_end_matches('/')),
        })
    }

    /// The provenance object this set records.
    pub fn provenance(&self) -> &Value {
        &self.provenance
    }

    /// Writes `bytes` to `rel` (a relative path inside the set's folder) through a temporary
    /// file, and lists it in the manifest.
    pub fn write(&mut self, rel: &str, bytes: &[u8]) -> Result<()> {
        let target = self.prepare(rel)?;
        let entry = land_bytes(&target, rel, bytes)?;
        self.add_entry(entry);
        Ok(())
    }

    /// [`write`](Self::write) of each of `files` (relative path, bytes), the same files
    /// and entries, listed in the manifest in the order given; but every name is journalled
    /// first and the files are then written, synced and renamed at once, each on a thread of
    /// its own (a sync waits for the disk, some 4 ms a file here, not for a core; one after
    /// the other the 10 small files of a simulated case took some 50 ms). On an error the
    /// first failing file's is returned and only the files before it in `files` are listed;
    /// any other that landed is in the journal, so the next run removes it.
    pub fn write_all(&mut self, files: &[(String, Vec<u8>)]) -> Result<()> {
        let targets = files
            .iter()
            .map(|(rel, _)| self.prepare(rel))
            .collect::<Result<Vec<_>>>()?;
        let landed: Vec<Result<FileEntry>> = std::thread::scope(|s| {
            let writers: Vec<_> = targets
                .iter()
                .zip(files)
                .map(|(target, (rel, bytes))| s.spawn(move || land_bytes(target, rel, bytes)))
                .collect();
            writers
                .into_iter()
                .map(|w| w.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
                .collect()
        });
        for entry in landed {
            self.add_entry(entry?);
        }
        Ok(())
    }

    /// The target path of `rel`, its folder made and the name journaled before anything is
    /// written under it (so that an interrupted run's files are found and removed).
    fn prepare(&self, rel: &str) -> Result<PathBuf> {
        let target = self.path_of(rel)?;
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("creating {}", parent.display()))?;
        }
        self.journal(rel)?;
        Ok(target)
    }

    /// Lists a written file in the manifest (replacing an earlier entry of the same path).
    fn add_entry(&mut self, entry: FileEntry) {
        match self.files.iter_mut().find(|f| f.path == entry.path) {
            Some(f) => *f = entry,
            None => self.files.push(entry),
        }
    }

    /// A staging base path for a file that another library writes itself (a figure, written
    /// by `squeal_figures` to `<base>.<ext>`): `.<name>.squeal-stage` beside `rel`, its files
    /// `<base>.<ext>` for each of `extensions` journalled so that a killed run's leftovers
    /// are removed by the next. The caller reads them back and [`write`](Self::write)s them.
    pub fn stage(&mut self, rel: &str, extensions: &[&str]) -> Result<PathBuf> {
        let target = self.path_of(rel)?;
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("creating {}", parent.display()))?;
        }
        let (folder, name) = match rel.rsplit_once('/') {
            Some((folder, name)) => (format!("{folder}/"), name),
            None => (String::new(), rel),
        };
        let staged = format!("{folder}.{name}.squeal-stage");
        for ext in extensions {
            self.journal(&format!("{staged}.{ext}"))?;
        }
        self.path_of(&staged)
    }

    /// Writes `value` as pretty JSON (with a final newline), refusing NaN and infinity with
    /// the JSON path of the offending number.
    pub fn write_json<T: Serialize + ?Sized>(&mut self, rel: &str, value: &T) -> Result<()> {
        self.write(rel, json_text(rel, value)?.as_bytes())
    }

    /// Writes CSV text, refusing non-finite numbers with their row and column.
    pub fn write_csv(&mut self, rel: &str, text: &str) -> Result<()> {
        check_csv(rel, text)?;
        self.write(rel, text.as_bytes())
    }

    /// A CSV file of the set written in pieces ([`StreamedCsv::write`], e.g. beside the
    /// computation that makes its rows), then landed by [`land`](Self::land): written to its
    /// temporary name, checked for non-finite numbers and hashed as it goes, so that at the
    /// end only the rename and the manifest entry remain. The same file, entry and checks as
    /// [`write_csv`](Self::write_csv) of the whole text.
    pub fn stream_csv(&self, rel: &str) -> Result<StreamedCsv> {
        let target = self.prepare(rel)?;
        let tmp = temporary_name(&target);
        let file =
            std::fs::File::create(&tmp).with_context(|| format!("writing {}", target.display()))?;
        Ok(StreamedCsv {
            rel: rel.to_owned(),
            target,
            tmp,
            file: Some(file),
            hasher: sha2::Sha256::default(),
            bytes: 0,
            header: None,
            rows: 0,
        })
    }

    /// Renames a [`stream_csv`](Self::stream_csv) file into place and lists it in the
    /// manifest.
    pub fn land(&mut self, mut streamed: StreamedCsv) -> Result<()> {
        let file = streamed
            .file
            .take()
            .context("land: the file was not written")?;
        rename_into_place(file, &streamed.tmp, &streamed.target)?;
        use sha2::Digest as _;
        let digest = std::mem::take(&mut streamed.hasher).finalize();
        self.add_entry(FileEntry {
            path: std::mem::take(&mut streamed.rel),
            bytes: streamed.bytes,
            sha256: squeal_loop::hex(&digest),
        });
        Ok(())
    }

    /// Ends the run: writes the manifest (last, atomically) and removes the journal.
    pub fn finish(self) -> Result<()> {
        self.write_manifest()?;
        remove_if_present(&self.journal_path)
    }

    /// Ends a [`nested`](Self::nested) set: writes its manifest and lists its files and
    /// manifest in `outer`'s (which it was made from) under its folder.
    pub fn finish_into(self, outer: &mut ResultSet) -> Result<()> {
        let folder = self
            .journal_prefix
            .strip_prefix(&outer.journal_prefix)
            .context("finish_into: not a set nested in this one")?
            .to_owned();
        self.journal(&self.manifest_name)?;
        let manifest = self.write_manifest()?;
        for f in self.files.iter().chain(std::iter::once(&manifest)) {
            outer.files.push(FileEntry {
                path: format!("{folder}{}", f.path),
                ..f.clone()
            });
        }
        Ok(())
    }

    /// Writes the manifest (atomically); its entry.
    fn write_manifest(&self) -> Result<FileEntry> {
        let mut manifest = json!({ "schema": MANIFEST_SCHEMA });
        if let (Some(m), Value::Object(p)) = (manifest.as_object_mut(), &self.provenance) {
            for (k, v) in p {
                if k != "schema" {
                    m.insert(k.clone(), v.clone());
                }
            }
            m.insert(
                "command_line".to_owned(),
                json!(std::env::args().collect::<Vec<_>>()),
            );
            m.insert("files".to_owned(), serde_json::to_value(&self.files)?);
        }
        let text = serde_json::to_string_pretty(&manifest)? + "\n";
        write_atomically(&self.dir.join(&self.manifest_name), text.as_bytes())?;
        Ok(FileEntry {
            path: self.manifest_name.clone(),
            bytes: text.len() as u64,
            sha256: sha256_hex(text.as_bytes()),
        })
    }

    fn journal(&self, rel: &str) -> Result<()> {
        let path = &self.journal_path;
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .with_context(|| format!("writing {}", path.display()))?;
        writeln!(f, "{}{rel}", self.journal_prefix)
            .with_context(|| format!("writing {}", path.display()))
    }

    fn path_of(&self, rel: &str) -> Result<PathBuf> {
        let p = Path::new(rel);
        let plain = p.components().all(|c| matches!(c, Component::Normal(_)));
        if rel.is_empty() || !plain {
            bail!("result file name {rel:?} must be a relative path without `..`");
        }
        Ok(self.dir.join(p))
    }

    /// Removes the files of an earlier set (complete: its manifest; interrupted: its
    /// journal), then the manifest and journal themselves, then folders left empty.
    fn remove_previous(&self) -> Result<()> {
        let manifest = self.dir.join(&self.manifest_name);
        let journal = &self.journal_path;
        let mut listed = Vec::new();
        if manifest.exists() {
            let text = std::fs::read_to_string(&manifest)
                .with_context(|| format!("reading {}", manifest.display()))?;
            let m: Value = serde_json::from_str(&text).with_context(|| {
                format!(
                    "{}: not a squeal manifest (remove it to reuse the folder)",
                    manifest.display()
                )
            })?;
            if m["schema"] != MANIFEST_SCHEMA {
                bail!(
                    "{}: schema is {}, expected {MANIFEST_SCHEMA} (remove it to reuse the folder)",
                    manifest.display(),
                    m["schema"]
                );
            }
            for f in m["files"].as_array().into_iter().flatten() {
                if let Some(p) = f["path"].as_str() {
                    listed.push(p.to_owned());
                }
            }
        }
        if journal.exists() {
            let text = std::fs::read_to_string(journal)
                .with_context(|| format!("reading {}", journal.display()))?;
            listed.extend(text.lines().map(str::to_owned));
        }
        for rel in &listed {
            let Ok(path) = self.path_of(rel) else {
                bail!(
                    "{}: lists {rel:?}, which is outside the folder; remove the manifest by hand",
                    manifest.display()
                );
            };
            remove_if_present(&path)?;
            remove_if_present(&temporary_name(&path))?;
            let mut dir = path.parent();
            while let Some(d) = dir {
                if d == self.dir || std::fs::remove_dir(d).is_err() {
                    break;
                }
                dir = d.parent();
            }
        }
        remove_if_present(&manifest)?;
        remove_if_present(journal)
    }
}

/// A CSV file of a [`ResultSet`] being written in pieces ([`ResultSet::stream_csv`]). Dropped
/// without being landed (an error, Ctrl-C), it removes its temporary file: nothing appears
/// under the file's name.
pub struct StreamedCsv {
    rel: String,
    target: PathBuf,
    tmp: PathBuf,
    file: Option<std::fs::File>,
    hasher: sha2::Sha256,
    bytes: u64,
    /// The header's column names, once the first line is written.
    header: Option<Vec<String>>,
    /// Rows written after the header.
    rows: usize,
}

impl StreamedCsv {
    /// Appends `text`, whole lines (the header line first), refusing a non-finite number
    /// with its row and column as [`ResultSet::write_csv`] does.
    pub fn write(&mut self, text: &str) -> Result<()> {
        let rows = match &self.header {
            Some(_) => text,
            None => {
                let (header, rest) = text.split_once('\n').unwrap_or((text, ""));
                self.header = Some(
                    header
                        .trim_end_matches('\r')
                        .split(',')
                        .map(str::to_owned)
                        .collect(),
                );
                rest
            }
        };
        let header: Vec<&str> = self.header.iter().flatten().map(String::as_str).collect();
        finite::check_csv_rows(&header, rows, self.rows)
            .map_err(|e| anyhow::anyhow!("{}: {e}", self.rel))?;
        self.rows += rows.lines().count();
        let file = self.file.as_mut().context("write: the file was landed")?;
        file.write_all(text.as_bytes())
            .with_context(|| format!("writing {}", self.target.display()))?;
        use sha2::Digest as _;
        self.hasher.update(text.as_bytes());
        self.bytes += text.len() as u64;
        Ok(())
    }
}

impl Drop for StreamedCsv {
    fn drop(&mut self) {
        if let Some(file) = self.file.take() {
            drop(file);
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// The text [`ResultSet::write_json`] writes to `rel` for `value`: pretty JSON with a final
/// newline, NaN and infinity refused with the JSON path of the offending number.
pub fn json_text<T: Serialize + ?Sized>(rel: &str, value: &T) -> Result<String> {
    finite::check_json(value).map_err(|e| anyhow::anyhow!("{rel}: {e}"))?;
    Ok(serde_json::to_string_pretty(value)? + "\n")
}

/// [`ResultSet::write_csv`]'s check of the CSV text of `rel`: no non-finite number (named
/// by its row and column).
pub fn check_csv(rel: &str, text: &str) -> Result<()> {
    finite::check_csv(text).map_err(|e| anyhow::anyhow!("{rel}: {e}"))
}

/// `bytes` landed at `target` through a temporary file ([`write_atomically`]) and the
/// manifest entry of `rel` for them.
fn land_bytes(target: &Path, rel: &str, bytes: &[u8]) -> Result<FileEntry> {
    write_atomically(target, bytes)?;
    Ok(FileEntry {
        path: rel.to_owned(),
        bytes: bytes.len() as u64,
        sha256: sha256_hex(bytes),
    })
}

/// The journal of a set whose manifest is `manifest_name`.
fn journal_name(manifest_name: &str) -> String {
    match manifest_name {
        "manifest.json" => JOURNAL.to_owned(),
        other => format!("{JOURNAL}-{other}"),
    }
}

/// The first entry of `dir`, if any (a name to show in the refusal).
fn first_entry(dir: &Path) -> Result<Option<String>> {
    let mut entries =
        std::fs::read_dir(dir).with_context(|| format!("reading {}", dir.display()))?;
    Ok(entries
        .next()
        .transpose()
        .with_context(|| format!("reading {}", dir.display()))?
        .map(|e| e.file_name().to_string_lossy().into_owned()))
}

fn remove_if_present(path: &Path) -> Result<()> {
    match std::fs::remove_file(path) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e).with_context(|| format!("removing {}", path.display())),
    }
}

fn temporary_name(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    target.with_file_name(format!(".{name}.squeal-tmp"))
}

/// Writes through a temporary file beside `target`, then renames it into place. On any
/// error the temporary file is removed and `target` is untouched.
fn write_atomically(target: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = temporary_name(target);
    let written = std::fs::File::create(&tmp).and_then(|mut f| f.write_all(bytes).map(|()| f));
    match written {
        Ok(f) => rename_into_place(f, &tmp, target),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(e).with_context(|| format!("writing {}", target.display()))
        }
    }
}

/// Syncs the written temporary file `tmp` and renames it to `target`. On any error the
/// temporary file is removed and `target` is untouched.
fn rename_into_place(file: std::fs::File, tmp: &Path, target: &Path) -> Result<()> {
    let landed = file.sync_data().and_then(|()| {
        drop(file);
        std::fs::rename(tmp, target)
    });
    if let Err(e) = landed {
        let _ = std::fs::remove_file(tmp);
        return Err(e).with_context(|| format!("writing {}", target.display()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A result folder's path for one test (not created), removed again when the test
    /// passes and kept for inspection when it fails.
    struct Scratch(PathBuf);

    impl std::ops::Deref for Scratch {
        type Target = Path;
        fn deref(&self) -> &Path {
            &self.0
        }
    }

    impl AsRef<Path> for Scratch {
        fn as_ref(&self) -> &Path {
            &self.0
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            if !std::thread::panicking() {
                let _ = std::fs::remove_dir_all(&self.0);
            }
        }
    }

    fn scratch(name: &str) -> Scratch {
        let d =
            std::env::temp_dir().join(format!("squeal-result-set-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        Scratch(d)
    }

    fn provenance() -> Value {
        json!({ "schema": "x/1", "scenario": "test", "seed": 3 })
    }

    fn read_manifest(dir: &Path) -> Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap()
    }

    #[test]
    fn manifest_lists_every_file_with_size_and_hash() {
        let d = scratch("manifest");
        let mut set = ResultSet::folder(&d, false, provenance()).unwrap();
        set.write("a.csv", b"x,y\n1,2\n").unwrap();
        set.write("case-0/b.json", b"{}\n").unwrap();
        set.finish().unwrap();
        let m = read_manifest(&d);
        assert_eq!(m["schema"], MANIFEST_SCHEMA);
        assert_eq!(m["seed"], 3);
        let files = m["files"].as_array().unwrap();
        assert_eq!(files.len(), 2);
        assert_eq!(files[0]["path"], "a.csv");
        assert_eq!(files[0]["bytes"], 8);
        // Independent check of the hash: the SHA-256 of "abc" (FIPS 180-2, appendix B.1).
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert_eq!(files[1]["sha256"], sha256_hex(b"{}\n"));
        assert!(!d.join(JOURNAL).exists());
    }

    #[test]
    fn files_written_at_once_are_those_written_one_by_one_in_the_same_order() {
        let files: Vec<(String, Vec<u8>)> = (0..12)
            .map(|i| {
                (
                    format!("case-{}/f{i}.csv", i % 3),
                    format!("x\n{i}\n").into_bytes(),
                )
            })
            .collect();
        let (one, all) = (scratch("one-by-one"), scratch("at-once"));
        let mut set = ResultSet::folder(&one, false, provenance()).unwrap();
        for (rel, bytes) in &files {
            set.write(rel, bytes).unwrap();
        }
        set.finish().unwrap();
        let mut set = ResultSet::folder(&all, false, provenance()).unwrap();
        set.write_all(&files).unwrap();
        set.finish().unwrap();
        assert_eq!(read_manifest(&all)["files"], read_manifest(&one)["files"]);
        for (rel, bytes) in &files {
            assert_eq!(&std::fs::read(all.join(rel)).unwrap(), bytes, "{rel}");
            let tmp = temporary_name(&all.join(rel));
            assert!(!tmp.exists(), "{}", tmp.display());
        }
    }

    #[test]
    fn a_file_that_fails_among_others_lists_only_those_before_it() {
        // The second file's name is taken by a folder: its rename fails, the others land.
        let d = scratch("one-fails");
        let mut set = ResultSet::folder(&d, false, provenance()).unwrap();
        std::fs::create_dir_all(d.join("b.csv/inside")).unwrap();
        let files = [("a.csv", "1\n"), ("b.csv", "2\n"), ("c.csv", "3\n")]
            .map(|(rel, text)| (rel.to_owned(), text.as_bytes().to_vec()));
        let e = set.write_all(&files).unwrap_err();
        assert!(format!("{e:#}").contains("b.csv"), "{e:#}");
        assert_eq!(
            set.files
                .iter()
                .map(|f| f.path.as_str())
                .collect::<Vec<_>>(),
            ["a.csv"]
        );
        drop(set); // the run ends on the error, without a manifest
        assert!(d.join("c.csv").exists() && !d.join(".b.csv.squeal-tmp").exists());
        // The next run removes what the journal lists, c.csv among them.
        std::fs::remove_dir_all(d.join("b.csv")).unwrap();
        let set = ResultSet::folder(&d, false, provenance()).unwrap();
        assert!(!d.join("a.csv").exists() && !d.join("c.csv").exists());
        set.finish().unwrap();
    }

    #[test]
    fn a_streamed_csv_lands_as_the_whole_text_written_at_once() {
        // The same text in three pieces (the header alone, then rows): the same file and
        // the same manifest entry (size, SHA-256) as `write_csv` of the whole.
        let text = "t,x\n0,1e0\n1,2.5e-3\n2,-4e1\n";
        let d = scratch("streamed");
        let mut set = ResultSet::folder(&d, false, provenance()).unwrap();
        let mut streamed = set.stream_csv("case-0/h.csv").unwrap();
        for piece in ["t,x\n", "0,1e0\n1,2.5e-3\n", "2,-4e1\n"] {
            streamed.write(piece).unwrap();
        }
        assert!(
            !d.join("case-0/h.csv").exists(),
            "visible before it is landed"
        );
        set.land(streamed).unwrap();
        set.write_csv("whole.csv", text).unwrap();
        set.finish().unwrap();
        assert_eq!(
            std::fs::read_to_string(d.join("case-0/h.csv")).unwrap(),
            text
        );
        let files = read_manifest(&d)["files"].clone();
        assert_eq!(files[0]["path"], "case-0/h.csv");
        assert_eq!(files[0]["bytes"], files[1]["bytes"]);
        assert_eq!(files[0]["sha256"], files[1]["sha256"]);
    }

    #[test]
    fn a_streamed_csv_refuses_nan_by_its_row_and_leaves_nothing_when_dropped() {
        // A NaN in the second piece's second row is row 3 of the file, named as
        // `check_csv` of the whole text names it; the dropped file leaves no trace.
        let d = scratch("streamed-nan");
        let set = ResultSet::folder(&d, false, provenance()).unwrap();
        let mut streamed = set.stream_csv("h.csv").unwrap();
        streamed.write("t,x\n0,1\n").unwrap();
        let err = streamed.write("1,2\n2,NaN\n").unwrap_err().to_string();
        let whole = finite::check_csv("t,x\n0,1\n1,2\n2,NaN\n").unwrap_err();
        assert_eq!(err, format!("h.csv: {whole}"));
        assert!(
            whole.contains("row 3") && whole.contains("column x"),
            "{whole}"
        );
        drop(streamed);
        set.finish().unwrap();
        let left: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(left, ["manifest.json"]);
    }

    #[test]
    fn a_rerun_removes_the_previous_set_and_keeps_nothing_stale() {
        let d = scratch("rerun");
        let mut set = ResultSet::folder(&d, false, provenance()).unwrap();
        set.write("old-figure.svg", b"<svg/>").unwrap();
        set.write("case-7/summary.json", b"{}").unwrap();
        set.finish().unwrap();
        let mut set = ResultSet::folder(&d, false, provenance()).unwrap();
        assert!(!d.join("old-figure.svg").exists());
        assert!(!d.join("case-7").exists());
        set.write("new.csv", b"a\n").unwrap();
        set.finish().unwrap();
        let names: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
    }

    #[test]
    fn an_interrupted_run_leaves_no_manifest_and_is_cleaned_by_the_next() {
        let d = scratch("interrupted");
        let mut set = ResultSet::folder(&d, false, provenance()).unwrap();
        set.write("summary.json", b"{}").unwrap();
        drop(set); // killed before finish
        assert!(!d.join("manifest.json").exists());
        assert!(d.join("summary.json").exists());
        let set = ResultSet::folder(&d, false, provenance()).unwrap();
        assert!(!d.join("summary.json").exists());
        set.finish().unwrap();
    }

    #[test]
    fn a_foreign_folder_is_refused_unless_forced() {
        let d = scratch("foreign");
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("notes.txt"), "mine").unwrap();
        let e = ResultSet::folder(&d, false, provenance())
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("--force") && e.contains("notes.txt"), "{e}");
        let set = ResultSet::folder(&d, true, provenance()).unwrap();
        set.finish().unwrap();
        assert!(
            d.join("notes.txt").exists(),
            "--force never deletes foreign files"
        );
    }

    #[test]
    fn non_finite_numbers_are_refused_before_anything_is_written() {
        let d = scratch("nan");
        let mut set = ResultSet::folder(&d, false, provenance()).unwrap();
        let e = set
            .write_json("summary.json", &json!({ "a": 1.0 }))
            .and_then(|()| set.write_json("loci.json", &vec![1.0, f64::NAN]))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("loci.json: [1]: NaN"), "{e}");
        assert!(!d.join("loci.json").exists());
        let e = set
            .write_csv("u.csv", "f,re\n1,inf\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("u.csv") && e.contains("column re"), "{e}");
    }

    #[test]
    fn names_outside_the_folder_are_refused() {
        let d = scratch("escape");
        let mut set = ResultSet::folder(&d, false, provenance()).unwrap();
        assert!(set.write("../x", b"").is_err());
        assert!(set.write("/tmp/x", b"").is_err());
    }

    #[test]
    fn a_nested_set_has_its_own_manifest_and_is_listed_and_cleaned_by_the_outer() {
        let d = scratch("nested");
        let outer = ResultSet::folder(&d, false, provenance()).unwrap();
        let mut inner = outer.nested("variants/a", json!({ "seed": 4 })).unwrap();
        inner.write("summary.json", b"{}").unwrap();
        drop(inner); // killed before the inner set finished: the outer journal knows its files
        let mut outer = ResultSet::folder(&d, false, provenance()).unwrap();
        assert!(
            !d.join("variants").exists(),
            "a killed run's nested files are removed"
        );
        let mut inner = outer.nested("variants/a", json!({ "seed": 4 })).unwrap();
        inner.write("summary.json", b"{}").unwrap();
        inner.finish_into(&mut outer).unwrap();
        outer.write("study.csv", b"v\n").unwrap();
        outer.finish().unwrap();
        let inner = read_manifest(&d.join("variants/a"));
        assert_eq!(inner["seed"], 4);
        assert_eq!(inner["files"][0]["path"], "summary.json");
        let listed: Vec<String> = read_manifest(&d)["files"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["path"].as_str().unwrap().to_owned())
            .collect();
        assert_eq!(
            listed,
            [
                "variants/a/summary.json",
                "variants/a/manifest.json",
                "study.csv"
            ]
        );
        let text = std::fs::read(d.join("variants/a/manifest.json")).unwrap();
        assert_eq!(read_manifest(&d)["files"][1]["sha256"], sha256_hex(&text));
        assert!(!d.join(JOURNAL).exists());
        // A rerun removes the nested set with the rest.
        ResultSet::folder(&d, false, provenance()).unwrap();
        assert!(!d.join("variants").exists());
    }

    #[test]
    fn beside_refuses_an_unlisted_file_and_replaces_its_own() {
        let d = scratch("beside");
        std::fs::create_dir_all(&d).unwrap();
        let main = d.join("wheel.json");
        std::fs::write(&main, "user's").unwrap();
        let e = ResultSet::beside(&main, false, provenance())
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("--force"), "{e}");
        let mut set = ResultSet::beside(&main, true, provenance()).unwrap();
        set.write("wheel.json", b"{}").unwrap();
        set.write("wheel-mesh.svg", b"<svg/>").unwrap();
        set.finish().unwrap();
        assert!(d.join("wheel.manifest.json").exists());
        // Its own earlier output is replaced without --force.
        let set = ResultSet::beside(&main, false, provenance()).unwrap();
        assert!(!d.join("wheel-mesh.svg").exists());
        set.finish().unwrap();
    }
}
