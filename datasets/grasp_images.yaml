# Dataset manifest. The data itself is never copied into this repository: it is read from the data
# root (default ../shared/data beside the checkout; see datasets/README.md). Check a copy with
#   scripts/verify-data --data-root DIR datasets/grasp_images.yaml
name: grasp_images
title: Labelled grasp images (one Cornell image, a Jacquard sample set)
description: >
  Images with grasp labels from two public grasping datasets. cornell/: one real 640 x 480 image
  of the Cornell Grasping Dataset (pcd0100) with its positive grasp rectangles. jacquard/: 6
  objects of the Jacquard sample set, 28 views in all (5 views each, one object with 3), each an
  RGB image with an object mask and grasp labels. Jacquard images are rendered from ShapeNet
  models, not recorded.
published:
  cornell:
    upstream: Cornell Grasping Dataset (Robot Learning Lab, Cornell University)
    reference: 'Y. Jiang, S. Moseson, A. Saxena, "Efficient grasping from RGBD images: learning using a new rectangle representation", ICRA 2011'
    repository: chansoopark98/tf_keras-Unknown-grasping
    path: utils/custom_data/pcd0100r.png, utils/custom_data/pcd0100cpos.txt
    commit: be0f68280ba0b293940a08732fd4a31e89a272cd
  jacquard:
    upstream: Jacquard Dataset (samples), grasps on ShapeNet objects
    reference: 'A. Depierre, E. Dellandréa, L. Chen, "Jacquard: a large scale dataset for robotic grasp detection", IROS 2018'
    repository: SteveHao74/ggcnn_shahao
    path: Jacquard_Samples/Samples/<object id>/
    commit: 37da8103da0674b34179bcc47d451c1f2c9ea3b2
licence:
  cornell: Cornell Grasping Dataset terms (research use); no licence file is included in this copy
  jacquard: Jacquard Dataset terms (non-commercial research use); no licence file is included in this copy
layout:
  folder: grasp_images/
  entries:
    - path: grasp_images/cornell/pcdNNNNr.png
      pattern: NNNN = 0100
      format: PNG 640 x 480, 8-bit RGB
    - path: grasp_images/cornell/pcdNNNNcpos.txt
      format: 'text, one corner "x y" [pixels] per line, 4 lines per rectangle, rectangles one after another (pcd0100cpos.txt: 16 lines, 4 rectangles)'
    - path: grasp_images/jacquard/<object id>/<view>_<object id>_RGB.png
      pattern: object id is a ShapeNet model hash (1a9fa4c269cfcc1b738e43095496b061, 1d7830c5d0322518d95aa859a460a9ec, 2206259551e94d263321831d2245cf06, 244cc8707720b66bac7e7b41e1ebe3e4, 2f486fc43af412df22ebff72a57eff4, 357e8e4114ebc429e1720743367d35c4); view 0-4 (0-2 for 1d7830c5d0322518d95aa859a460a9ec)
      format: PNG 1024 x 1024, 8-bit RGB
    - path: grasp_images/jacquard/<object id>/<view>_<object id>_mask.png
      format: PNG 1024 x 1024, 8-bit grey object mask
    - path: grasp_images/jacquard/<object id>/<view>_<object id>_grasps.txt
      format: text, one grasp per line "x;y;theta;opening;jaw_size"
      fields:
        x: grasp centre column [pixels]
        y: grasp centre row [pixels]
        theta: grasp angle [degrees]
        opening: gripper opening [pixels]
        jaw_size: jaw size [pixels]
used_by:
  studies: []
  tests: []
  planned: grasp-point classifier on a real image (Cornell loader and smoke test); grasp-point classifiers on external labelled images (Jacquard)
files:
  - {path: grasp_images/cornell/pcd0100cpos.txt, sha256: 8670a915e7321ccc4b0c02d320b3b5726875b99ed591b04f65442f378b814827}
  - {path: grasp_images/cornell/pcd0100r.png, sha256: ad47c83d62c3ea23c54541e966f0b4f9c19deafaf0a8436bc98e372a8170f4d5}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/0_1a9fa4c269cfcc1b738e43095496b061_RGB.png, sha256: 227cd63c983cf48e20b79941ad7076443f276d3698d0aa8c1030437afa26e87d}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/0_1a9fa4c269cfcc1b738e43095496b061_grasps.txt, sha256: d9418cc1a98b3cfc5c109e65239266e06545e29b73eaa4e5028fa5d878770525}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/0_1a9fa4c269cfcc1b738e43095496b061_mask.png, sha256: a29d625dd3b1ddbdccdbb45fe8441901a94661ecadc6d985c0b9944de80af03e}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/1_1a9fa4c269cfcc1b738e43095496b061_RGB.png, sha256: 6b9de3126d3e98d40c180ed57d80589ac7b7be5dbb32c4945489f4b630f08041}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/1_1a9fa4c269cfcc1b738e43095496b061_grasps.txt, sha256: 9952edbbc4a94e0dc3604ac11250ccb82b3f171a8f03fb98962f910b40b0dce2}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/1_1a9fa4c269cfcc1b738e43095496b061_mask.png, sha256: 761665610cb4c96f0073a76fad4ffdae72b7584f5a69d8284c70ae5bb08d44b9}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/2_1a9fa4c269cfcc1b738e43095496b061_RGB.png, sha256: 5f6216e6eb469c1cb3925f209cfa82d908063a8e034262311f057ccf3d91dbea}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/2_1a9fa4c269cfcc1b738e43095496b061_grasps.txt, sha256: 30df75265735cae058a768861d65f46ef32f590027d132d18491d1e9bb380eeb}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/2_1a9fa4c269cfcc1b738e43095496b061_mask.png, sha256: 5c7c776d03b8bcf9617ee7f022abdd4bf624f9a9f33120114f7bce500f488c54}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/3_1a9fa4c269cfcc1b738e43095496b061_RGB.png, sha256: 35226f18e4c580b628d1a25916cc0d14b62d367c621135572ae9e8491a631339}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/3_1a9fa4c269cfcc1b738e43095496b061_grasps.txt, sha256: ecc681020c010ce6ee685f8e6a850648b8e14022e012109736d410f43c2c93be}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/3_1a9fa4c269cfcc1b738e43095496b061_mask.png, sha256: f8d3c404f08c3a09ab02ad13d8f3547f812c3a1756dab1d944be7479a55bf9c1}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/4_1a9fa4c269cfcc1b738e43095496b061_RGB.png, sha256: 455a8b1423455d115fb2244caa364d8d918577a48a3f5d15de7be5a975dfcfeb}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/4_1a9fa4c269cfcc1b738e43095496b061_grasps.txt, sha256: 647d3441028c0e3105e074601c751288c99f770be68412db00b053f140a6e870}
  - {path: grasp_images/jacquard/1a9fa4c269cfcc1b738e43095496b061/4_1a9fa4c269cfcc1b738e43095496b061_mask.png, sha256: 30f592005eb8b740fcb7a7de179fa1ce8e282b75f3f7c9a2e5c3ab5e34dcf02d}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/0_1d7830c5d0322518d95aa859a460a9ec_RGB.png, sha256: 0c601c657c0f270ca636007c1c699550b51d874132a008349e7251b8fcca3c67}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/0_1d7830c5d0322518d95aa859a460a9ec_grasps.txt, sha256: fb46bfe5b2ed786fab19c3d202e43b66205b421e6c53ea2464cb14056f3b1bc3}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/0_1d7830c5d0322518d95aa859a460a9ec_mask.png, sha256: f5637408c3e4684212bc3dd26bd494daed3c66866239f6a34bbe5ecfbe8a0550}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/1_1d7830c5d0322518d95aa859a460a9ec_RGB.png, sha256: 2a49509f77f0f9149dcd0229125d34b9f4831449c92d95ea01c546392927d5a2}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/1_1d7830c5d0322518d95aa859a460a9ec_grasps.txt, sha256: eb4f7511c51a6116e50e68aee8cf141265e1b631498b657882760ccb9f28f8f8}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/1_1d7830c5d0322518d95aa859a460a9ec_mask.png, sha256: 481b052547807299751def7de38ed49b8bef9ffb5ee2a17ea14b5c9ecf9118f2}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/2_1d7830c5d0322518d95aa859a460a9ec_RGB.png, sha256: b579ba734c7595ce0ba7a76c7b7440f76978d78af83db236e15d3155a01f90d9}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/2_1d7830c5d0322518d95aa859a460a9ec_grasps.txt, sha256: 796757ef74220be83f4ff198a0765128a1d8667266e562fe2cfaced20fe2b15b}
  - {path: grasp_images/jacquard/1d7830c5d0322518d95aa859a460a9ec/2_1d7830c5d0322518d95aa859a460a9ec_mask.png, sha256: 4836d64ae2cdc065d990aa7548137000a8c1a5283d20b6340b765ece2b6b7209}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/0_2206259551e94d263321831d2245cf06_RGB.png, sha256: 90c4a415f2f8e9b14534bc25d35bfb44b3e858372f3837f22402ec608c9c600d}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/0_2206259551e94d263321831d2245cf06_grasps.txt, sha256: 225219285e5ea1e673de0fa2aa56525b3d2e5e9e34e15958ec1bf1239ce2fd94}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/0_2206259551e94d263321831d2245cf06_mask.png, sha256: d77f83161a88999aa3ed894c83333dd26c930e49176de9cb3b83d49cc9fc6fbe}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/1_2206259551e94d263321831d2245cf06_RGB.png, sha256: 0a235aa13b67a8f88bd161d46abeeac7373bf6cab16b175e13974e4694b263aa}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/1_2206259551e94d263321831d2245cf06_grasps.txt, sha256: 85bd53c9a45ec644d04c931a032dff2dda5b8f99114867f5df57bdac0e34ac4d}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/1_2206259551e94d263321831d2245cf06_mask.png, sha256: d5652d3bda8e83d9a6e233ef1d8630b819e10c79acd7facfacbe85c5a01fcceb}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/2_2206259551e94d263321831d2245cf06_RGB.png, sha256: 0fa7f1e33c878dc16628819ce1ccd0cef304adb4b648561f5797009cbe4a6e7e}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/2_2206259551e94d263321831d2245cf06_grasps.txt, sha256: 948d659804b410694687fbf6e6962381d98825d3d2ecddceb2cc15ae4844577b}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/2_2206259551e94d263321831d2245cf06_mask.png, sha256: d6262e53ebba09b3907b7965fc3e28f7b6f28726269de0ffa840fea827b069ab}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/3_2206259551e94d263321831d2245cf06_RGB.png, sha256: e7d1fbffadbfc850e27e392b2b87844ca76dafac3a52d3515b753edeab52934a}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/3_2206259551e94d263321831d2245cf06_grasps.txt, sha256: 9e90389dcc7e980ce81638b2d5a8bc12316d892c14a37ea7cdb0443b1d788560}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/3_2206259551e94d263321831d2245cf06_mask.png, sha256: 49a35c210dcacb7bcdf28f9a9fcb775eb978db81245ecd0911659f491bfc3746}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/4_2206259551e94d263321831d2245cf06_RGB.png, sha256: 5d9bbb52f6b980a4bb04d697b51eb1d5cb9565e0b0ee250916e8f15c3c5abd70}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/4_2206259551e94d263321831d2245cf06_grasps.txt, sha256: 22419139add6df4769a415fe4499f8f1fef2043f74bc1b5036fb55433fa550b1}
  - {path: grasp_images/jacquard/2206259551e94d263321831d2245cf06/4_2206259551e94d263321831d2245cf06_mask.png, sha256: 471a3cb979fb0353c9fa9a8d2e2d5b223f80551c5033041abe8d183cbd277749}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/0_244cc8707720b66bac7e7b41e1ebe3e4_RGB.png, sha256: e506d2a25e4c8171a9a6b59a256d42ed340277582bed9a34728b32db1fb1e192}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/0_244cc8707720b66bac7e7b41e1ebe3e4_grasps.txt, sha256: ce3eff7dcd4dcbf0a2bfe91ba619b73673ca5e8e924903a70fc0ae07dc5c49ea}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/0_244cc8707720b66bac7e7b41e1ebe3e4_mask.png, sha256: e6f6cd55ee5d6d08adf32fcdc457f08e493b335fe28df7f6c5467e67c3ff2584}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/1_244cc8707720b66bac7e7b41e1ebe3e4_RGB.png, sha256: ac8390b5123600ae8013af0a2797b6804890d6873f7b9f4e08a5545503843723}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/1_244cc8707720b66bac7e7b41e1ebe3e4_grasps.txt, sha256: c712a888c9adcd45460d006aa0a85a4f984681b7fe477ca21a5cdce818dd9954}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/1_244cc8707720b66bac7e7b41e1ebe3e4_mask.png, sha256: 3099ab3f020e2b0956ed3197e5897d9aaf82cc5bd80ae06383932c5ef5cdbb35}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/2_244cc8707720b66bac7e7b41e1ebe3e4_RGB.png, sha256: 84e7e7003861a9bc0e949c39be5ef4ee356de98d9f2046329aeaaa446f3e0753}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/2_244cc8707720b66bac7e7b41e1ebe3e4_grasps.txt, sha256: beb6869d975c76b05f6a9a6feaee59b744a492665d6d7d4787a254b7088f8c6a}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/2_244cc8707720b66bac7e7b41e1ebe3e4_mask.png, sha256: f6ceafa01d3eb7c03e516b82ec8646891089fa05a53a83f00464057f988ee4e4}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/3_244cc8707720b66bac7e7b41e1ebe3e4_RGB.png, sha256: 1ba896e87593f3b4a8e3f61aab04589a0e074bc35794a6f4d5fb5eb5618546b4}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/3_244cc8707720b66bac7e7b41e1ebe3e4_grasps.txt, sha256: 0528319e614d4a23f798128637a31edc74baf29bd861253ace9e9a3ae50ddaae}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/3_244cc8707720b66bac7e7b41e1ebe3e4_mask.png, sha256: 1b7a61f4fd452113f261968e3d32e33cc47c990d2a3d0eb916a5d450245455c4}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/4_244cc8707720b66bac7e7b41e1ebe3e4_RGB.png, sha256: 8daad5882598c5c45dfb7f3fca89be6e7ff857239c20428cd3e4be6ad79aa4a9}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/4_244cc8707720b66bac7e7b41e1ebe3e4_grasps.txt, sha256: 8f5341d3bccb7a1473f45bf194d7aebc5c1f12ef8209b6057c5fe57b15b3aac1}
  - {path: grasp_images/jacquard/244cc8707720b66bac7e7b41e1ebe3e4/4_244cc8707720b66bac7e7b41e1ebe3e4_mask.png, sha256: 8241a8799404c601ec13039b2059b9771a1b5008f5b5c685826e982f6e6a897c}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/0_2f486fc43af412df22ebff72a57eff4_RGB.png, sha256: 60d1fc383e22636f7dc2d291f05af2173b865c63a7212e84b1d3d34a21358288}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/0_2f486fc43af412df22ebff72a57eff4_grasps.txt, sha256: 919736e38a71c8df47a1544017e8d84562a54b83eab21cedc3d0bc212d4d61d2}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/0_2f486fc43af412df22ebff72a57eff4_mask.png, sha256: 6647a20b263d2ae6ff3852e1d04ed6836397f553bbfb7c10e324bae7c9f6eaed}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/1_2f486fc43af412df22ebff72a57eff4_RGB.png, sha256: 95e480e0ebf6da023c79c94c80b043d91850b0ed651a72b2a4a9f7db78ee29ed}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/1_2f486fc43af412df22ebff72a57eff4_grasps.txt, sha256: ca069507d95f112275361324905ff36b36b9fc48efd8405705bf1e085a9376eb}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/1_2f486fc43af412df22ebff72a57eff4_mask.png, sha256: e7b245a887779043ee47013d4c1624dae956ff7b8439823397ee0cf46a738462}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/2_2f486fc43af412df22ebff72a57eff4_RGB.png, sha256: 5fdb5d39c410f5646c15a2bbec0a6aab7a024c09451ec07ca83a214d47d834d1}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/2_2f486fc43af412df22ebff72a57eff4_grasps.txt, sha256: b9d55a1dcac1655f486a2e69011694a139b9578f949f6a3486af468796c3e15f}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/2_2f486fc43af412df22ebff72a57eff4_mask.png, sha256: f994d77f0fb78e18148c75a576fe5508ab53b78d745fed92144da720a2fe1a15}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/3_2f486fc43af412df22ebff72a57eff4_RGB.png, sha256: 7d704be16fe82c1ffc7146701ec53470ef2bb53e6661ac08c593da6d14e211ae}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/3_2f486fc43af412df22ebff72a57eff4_grasps.txt, sha256: 78c33df8053be88ee5852c3a82711a8606c70b52f045b8d7a3c91af21b11b73a}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/3_2f486fc43af412df22ebff72a57eff4_mask.png, sha256: 41a902c1369b7a117e4d4d3a7f3dd585af19db1b9caded48da1b95e6711d1496}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/4_2f486fc43af412df22ebff72a57eff4_RGB.png, sha256: 43e7e61915c868efb98329afaee2809bd7e80405e0817fcc11275539556a4b24}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/4_2f486fc43af412df22ebff72a57eff4_grasps.txt, sha256: a527181c90b7baac5cc57afdccab4b42277345bae4628b7a8b732ab34a0ae8ae}
  - {path: grasp_images/jacquard/2f486fc43af412df22ebff72a57eff4/4_2f486fc43af412df22ebff72a57eff4_mask.png, sha256: 15372099f0d1c30a5e0aa76221fff661bce8ff74cd554d4ea768b9924f40599b}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/0_357e8e4114ebc429e1720743367d35c4_RGB.png, sha256: 4c8edd492ce9af0253b1355eabe8a1e01d4d7e4c763f548f8d74431c4871586b}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/0_357e8e4114ebc429e1720743367d35c4_grasps.txt, sha256: db6bef8eb43ea50504918f0919aa7109d4ea61abbab0d665574009033317ff7a}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/0_357e8e4114ebc429e1720743367d35c4_mask.png, sha256: c263dd3b07c13cdce81037463792cf7fd393f070257b936f54e4200b48cec1b2}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/1_357e8e4114ebc429e1720743367d35c4_RGB.png, sha256: 4e80863fa4d73681361ff69efa0661c336e359c1650f4ce30b66e56037ddd300}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/1_357e8e4114ebc429e1720743367d35c4_grasps.txt, sha256: bf0a0d8dba2f98d48859a6ae77774a656bf9ca8537dcedd1c7c7d2f82ee728c6}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/1_357e8e4114ebc429e1720743367d35c4_mask.png, sha256: fe4a6b69811cee4cb4e05d968530a1c035525524b2ed068b4fd75bff8ed31a5c}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/2_357e8e4114ebc429e1720743367d35c4_RGB.png, sha256: 1ccc23e023a8c37e2d9201a712afcf83f0b426780c23f7d664af395633ac9225}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/2_357e8e4114ebc429e1720743367d35c4_grasps.txt, sha256: 98bede698664215dbe67492f33d1e186996af397a23f243dec8abf08de1f929b}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/2_357e8e4114ebc429e1720743367d35c4_mask.png, sha256: 1785e690c4af99146678a79330d5ca420cc068830dd47e8194f5fb5ef1128888}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/3_357e8e4114ebc429e1720743367d35c4_RGB.png, sha256: b2af8e0049c68cea0e392ec75da999b0e91c47639ba4d6657cb26a6a824a2278}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/3_357e8e4114ebc429e1720743367d35c4_grasps.txt, sha256: 6f6801b5feb588468728ac05d164f905bdf485b4f62dfaacd0a662b13f6a2a8f}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/3_357e8e4114ebc429e1720743367d35c4_mask.png, sha256: 35618fdd2739bf761d42bec9b79e6cebb5b96495f9e40b564094e9dd07681969}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/4_357e8e4114ebc429e1720743367d35c4_RGB.png, sha256: 24ab76b45fdd23b3f6a949241a2788efd5f4536b76a5d9b5e10d13093e7833c6}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/4_357e8e4114ebc429e1720743367d35c4_grasps.txt, sha256: 0bb45f67881a7d48144c92faee3c2ea3cee673366d089cf4ec9ec7b1608e216b}
  - {path: grasp_images/jacquard/357e8e4114ebc429e1720743367d35c4/4_357e8e4114ebc429e1720743367d35c4_mask.png, sha256: b3cc9ea0c085852aa9ccfdd0248fcc08c612f4d42b95295eb739327af52a4536}
